"""One benchmark configuration, in its own process (see supermvs_deploy.bench)."""

import json
import sys


def main():
    spec = json.loads(sys.argv[1])
    from supermvs_deploy.bench import time_backend

    from .models import open_backend

    backend = "torch" if spec["backend"] == "torch" else "onnx"
    engine = spec["backend"] if spec["backend"] in ("onnxruntime", "openvino") else "auto"
    runner, info = open_backend(spec["model"], backend=backend, device=spec["device"], engine=engine,
                                precision=spec["precision"], log=lambda m: None)
    out = time_backend(runner, spec["height"], spec["width"], spec["views"], repeat=spec["repeat"],
                       whole=spec.get("mode") == "chain")
    out["provider"] = runner.provider
    out["precision"] = runner.precision  # what "auto" resolved to
    out["weights"] = (info.get("checkpoint_meta") or {}).get("kind", "see checkpoint")
    print(json.dumps(out))


if __name__ == "__main__":
    main()
