// The report's 3D viewer: decodes the page's cloud payload and draws it with three.js (viewer.js).
(function () {
  "use strict";
  const T = SuperMVSViewer;
  const data = JSON.parse(document.getElementById("cloud-data").textContent);
  const bytes = (b64) => Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
  const box = document.getElementById("viewer");
  let renderer;
  try {
    renderer = new T.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  } catch (err) {  // WebGL off or unavailable: say so in the box rather than leave it blank
    box.textContent = "The 3D viewer needs WebGL, which this browser has not enabled (" + err.message +
      "). The cloud is the run's fused PLY: open it in MeshLab, CloudCompare or Open3D.";
    box.classList.add("no-webgl");
    return;
  }
  renderer.setPixelRatio(1);
  renderer.setSize(box.clientWidth, box.clientHeight);
  box.appendChild(renderer.domElement);
  const scene = new T.Scene();
  scene.background = new T.Color(0x111111);

  // Points: 16-bit coordinates over the bounding box back to scene units, from the box's corner
  // data.lo (as the frusta and the pose are: float32 would round a georeferenced cloud's coordinates).
  const q = new Uint16Array(bytes(data.points).buffer);
  const pos = new Float32Array(q.length);
  for (let i = 0; i < q.length; i++) pos[i] = (q[i] / 65535) * data.span[i % 3];
  const geom = new T.BufferGeometry();
  geom.setAttribute("position", new T.BufferAttribute(pos, 3));
  const rgb = bytes(data.colors);
  const rgbColors = new Float32Array(rgb.length);
  for (let i = 0; i < rgb.length; i++) rgbColors[i] = rgb[i] / 255;
  let confColors = null;
  if (data.confidence) {
    // viridis, five stops
    const stops = [[0.267, 0.005, 0.329], [0.229, 0.322, 0.546], [0.128, 0.567, 0.551], [0.369, 0.789, 0.383],
                   [0.993, 0.906, 0.144]];
    const conf = bytes(data.confidence);
    confColors = new Float32Array(conf.length * 3);
    for (let i = 0; i < conf.length; i++) {
      const t = (conf[i] / 255) * 4, k = Math.min(Math.floor(t), 3), f = t - k;
      for (let c = 0; c < 3; c++) confColors[3 * i + c] = stops[k][c] * (1 - f) + stops[k + 1][c] * f;
    }
  } else {
    document.querySelector("#mode option[value=confidence]").disabled = true;
  }
  geom.setAttribute("color", new T.BufferAttribute(rgbColors, 3));
  const material = new T.PointsMaterial({ size: 2, sizeAttenuation: false, vertexColors: true });
  const points = new T.Points(geom, material);
  scene.add(points);

  const lines = new T.BufferGeometry();
  lines.setAttribute("position", new T.BufferAttribute(new Float32Array(bytes(data.frusta).buffer), 3));
  const frusta = new T.LineSegments(lines, new T.LineBasicMaterial({ color: 0xff8844 }));
  scene.add(frusta);

  const camera = new T.PerspectiveCamera(50, box.clientWidth / box.clientHeight, data.extent * 1e-3, data.extent * 20);
  camera.up.set(...data.up);  // OrbitControls takes its orbit axis from camera.up when it is made
  const controls = new T.OrbitControls(camera, renderer.domElement);
  function reset() {
    // start behind the first camera, looking at the cloud's median point
    const eye = new T.Vector3(...data.eye), target = new T.Vector3(...data.target);
    eye.addScaledVector(eye.clone().sub(target), 0.3);
    camera.position.copy(eye);
    controls.target.copy(target);
    controls.update();
  }
  reset();
  function draw() { renderer.render(scene, camera); }
  controls.addEventListener("change", draw);
  document.getElementById("size").addEventListener("input", (e) => { material.size = +e.target.value; draw(); });
  document.getElementById("mode").addEventListener("change", (e) => {
    geom.setAttribute("color", new T.BufferAttribute(e.target.value === "confidence" ? confColors : rgbColors, 3));
    draw();
  });
  document.getElementById("frusta").addEventListener("change", (e) => { frusta.visible = e.target.checked; draw(); });
  document.getElementById("reset").addEventListener("click", () => { reset(); draw(); });
  window.addEventListener("resize", () => {
    renderer.setSize(box.clientWidth, box.clientHeight);
    camera.aspect = box.clientWidth / box.clientHeight;
    camera.updateProjectionMatrix();
    draw();
  });
  draw();
  // what tests (and curious users) can read back
  window.supermvsReport = { points: geom.attributes.position.count, total: data.total, cameras: data.frusta ? lines.attributes.position.count / 16 : 0, ready: true };
})();
