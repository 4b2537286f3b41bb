"""supermvs-deploy: run the SuperMVS multi-view stereo network in production.

The runtime library (this package) needs numpy, onnxruntime, OpenCV and, for fusion,
evaluation and synthetic scenes, Open3D. It never imports PyTorch.
"""

__version__ = "0.1.0"
