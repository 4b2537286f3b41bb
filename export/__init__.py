"""PyTorch side of supermvs-deploy: the SuperMVS model, checkpoints and ONNX export.

Installed as ``supermvs_export``. The runtime (``supermvs_deploy``) never imports it.
"""
