"""The project's error types. The CLI prints any of them as one line and exits non-zero."""


class SupermvsError(Exception):
    """Base of every error a user can cause with bad input; printed without a traceback."""


class SceneError(SupermvsError):
    """A scene file (cam, pair, image, depth map) is missing or malformed.

    The message always starts with the offending path.
    """

    def __init__(self, path, fault):
        self.path = str(path)
        self.fault = fault
        super().__init__(f"{self.path}: {fault}")

    def __reduce__(self):  # so it crosses process boundaries (parallel fusion) intact
        return type(self), (self.path, self.fault)


class FormatError(SceneError):
    """A PFM or PLY file cannot be parsed."""


class OptionsError(SupermvsError):
    """An options dataclass holds a bad value; the message names the field."""


class CheckpointError(SupermvsError):
    """A checkpoint is unreadable, unsafe, or does not match the model."""


class ModelContractError(SupermvsError):
    """An ONNX graph or manifest does not match the contract the runner expects."""


class DependencyError(SupermvsError):
    """An optional dependency (Open3D, PyTorch, a CUDA provider) is missing or broken."""


# What to install when a command needs PyTorch (export, checkpoints, training, --backend torch).
EXPORT_EXTRA = "pip install 'supermvs-deploy[export]'"
# What to install when a command needs pycolmap (sfm, undistorting a COLMAP model, reconstruct from photos).
COLMAP_EXTRA = "pip install 'supermvs-deploy[colmap]'"
