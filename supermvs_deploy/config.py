"""The model configuration: one dataclass, serialized into every artifact (checkpoint,
manifest, run.json). Pure Python, so the runtime reads it without PyTorch.

Defaults are the paper's implementation section (SPEC section 1): four stages at H/8,
H/4, H/2 and H with 64/32/16/8 feature channels, 48/16/8/8 planes, hypothesis ranges
1.0/0.38/0.16/0.04 of ``d_max - d_min``, stage 1 uniform and the others placed by
SampleNet. ``ModelConfig.uniform()`` is the paper's US ablation (every stage uniform).
Five fields change graphs but have no weights, so trained weights can take them at bundling:
``ranges``, ``regression_window``, ``initial_spacing``, ``later_spacing`` and ``min_seen_sources``;
at their defaults (the paper's) the last four are left out of the serialized form, which older
toolkits then still read.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields

from .errors import OptionsError

SAMPLINGS = ("uniform", "nonuniform")
# Stage 1's planes: evenly spaced in depth (the paper) or in log depth, finer near the front of the
# range, where a plane step moves the image most (hololens-000, 0.5-7 m: 46 % of its pixels in the
# first 20 % of the range).
# Later stages' hypothesis spans: a share of the range in depth (the paper: the same span at every
# pixel) or of the range in log depth around the previous stage's depth (a span proportional to it).
SPACINGS = ("depth", "log_depth")
# Fields that change graphs, not weights; those of OPTIONAL are left out of artifacts at their defaults.
OPTIONAL = ("regression_window", "initial_spacing", "later_spacing", "min_seen_sources")
WEIGHTLESS = ("ranges",) + OPTIONAL
STAGE_SCALES = (8, 4, 2, 1)  # each stage's resolution is H / scale
# Bounds far above any trained network's (the paper's widest is 64 channels, 48 planes): a
# configuration read from a file beyond them would only allocate without end.
MAX_WIDTH = 1024
MAX_PLANES = 512


def _check_whole(name: str, value, low: int, high: int, where: str = "") -> None:
    """Refuse ``value`` unless it is a whole number (not a bool or a float) in ``[low, high]``."""
    kind = "" if type(value) is int else f" ({type(value).__name__}, not int)"
    if kind or not low <= value <= high:
        raise OptionsError(f"{name}: {where or 'got '}{value!r}{kind}; must be a whole number from {low} to {high}")


@dataclass(frozen=True)
class ModelConfig:
    feature_channels: tuple[int, ...] = (64, 32, 16, 8)
    planes: tuple[int, ...] = (48, 16, 8, 8)
    ranges: tuple[float, ...] = (1.0, 0.38, 0.16, 0.04)
    sampling: tuple[str, ...] = ("uniform", "nonuniform", "nonuniform", "nonuniform")
    feature_base: int = 8          # width of the feature U-Net's full-resolution layer
    reg_base: int = 8              # width of each 3D U-Net's first layer
    patch_size: int = 8            # SampleNet patch embedding
    sample_channels: int = 32      # SampleNet width
    confidence_planes: int = 4     # photometric confidence: probability mass of the nearest planes
    # Per stage, depth is the expectation over the planes within this many of the most probable
    # one (0: over all planes, the paper's regression).
    regression_window: tuple[int, ...] = (0, 0, 0, 0)
    initial_spacing: str = "depth"
    later_spacing: str = "depth"
    # Per stage, the cost volume's variance: 0, over all views (the paper's; a source that does not
    # see a sample adds a zero, which favours depths where every source sees the pixel: farther ones,
    # for a camera moving sideways); k > 0, over the reference and the sources that see the sample
    # wherever at least k of them do, else over all views.
    min_seen_sources: tuple[int, ...] = (0, 0, 0, 0)

    @property
    def stages(self) -> int:
        return len(self.planes)

    @classmethod
    def uniform(cls, **kw) -> "ModelConfig":
        """The all-uniform ablation (US): same network, no SampleNet."""
        return cls(sampling=("uniform",) * len(kw.get("planes", cls.planes)), **kw)

    def validate(self) -> "ModelConfig":
        n = len(self.planes)
        if n != len(STAGE_SCALES):
            raise OptionsError(f"planes: the network has {len(STAGE_SCALES)} stages, got {n} plane counts")
        for name in ("feature_channels", "ranges", "sampling", "regression_window", "min_seen_sources"):
            if len(getattr(self, name)) != n:
                raise OptionsError(f"{name}: needs one value per stage ({n}), got {len(getattr(self, name))}")
        for k, d in enumerate(self.planes):
            _check_whole("planes", d, 8, MAX_PLANES, f"stage {k + 1} has ")
            if d % 8:
                raise OptionsError(f"planes: stage {k + 1} has {d}; the 3D U-Net needs a multiple of 8")
        for k, c in enumerate(self.feature_channels):
            _check_whole("feature_channels", c, 1, MAX_WIDTH, f"stage {k + 1} has ")
        for k, r in enumerate(self.ranges):
            if type(r) not in (int, float) or not 0 < r <= 1:
                kind = "" if type(r) in (int, float) else f" ({type(r).__name__}, not float)"
                raise OptionsError(f"ranges: stage {k + 1} has {r!r}{kind}; must be in (0, 1]")
        for k, s in enumerate(self.sampling):
            if s not in SAMPLINGS:
                raise OptionsError(f"sampling: stage {k + 1} is {s!r}; expected one of {SAMPLINGS}")
        for name in ("initial_spacing", "later_spacing"):
            if getattr(self, name) not in SPACINGS:
                raise OptionsError(f"{name}: {getattr(self, name)!r}; expected one of {SPACINGS}")
        if self.sampling[0] != "uniform":
            raise OptionsError("sampling: stage 1 has no previous depth and must be 'uniform'")
        for name in ("regression_window", "min_seen_sources"):
            for k, r in enumerate(getattr(self, name)):
                _check_whole(name, r, 0, MAX_PLANES, f"stage {k + 1} has ")
        for name in ("feature_base", "reg_base", "patch_size", "sample_channels", "confidence_planes"):
            _check_whole(name, getattr(self, name), 1, MAX_WIDTH)
        # SampleNet embeds patches at 1/4 size and up, and sizes are multiples of 64: 16 | H/4 for any of them
        if 16 % self.patch_size:
            raise OptionsError(f"patch_size: {self.patch_size} does not divide 16 (1, 2, 4, 8 or 16: SampleNet's "
                               "patches must tile every stage, the 1/4-size one included)")
        if self.confidence_planes > min(self.planes):
            raise OptionsError(f"confidence_planes: {self.confidence_planes} exceeds the smallest plane count")
        return self

    def to_dict(self) -> dict:
        out = {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}
        changed = ModelConfig().weightless_changes(self)
        for name in set(OPTIONAL) - set(changed):  # the paper's: artifacts stay readable by older toolkits
            del out[name]
        return out

    def weightless_changes(self, other: "ModelConfig") -> dict:
        """The ``WEIGHTLESS`` fields whose values ``other`` changes, ``{name: other's value}``."""
        def plain(v):
            return tuple(v) if isinstance(v, list) else v
        return {k: getattr(other, k) for k in WEIGHTLESS if plain(getattr(other, k)) != plain(getattr(self, k))}

    @classmethod
    def from_dict(cls, data: dict) -> "ModelConfig":
        if not isinstance(data, dict):
            raise OptionsError(f"model configuration must be a mapping, got {type(data).__name__}")
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise OptionsError(f"model configuration: unknown field(s) {', '.join(unknown)}")
        for f in fields(cls):  # a string would pass as a sequence of its characters
            if isinstance(f.default, tuple) and f.name in data and not isinstance(data[f.name], list):
                raise OptionsError(f"model configuration: {f.name}: expected a list, got {data[f.name]!r}")
        kw = {k: tuple(v) if isinstance(v, list) else v for k, v in data.items()}
        try:
            return cls(**kw).validate()
        except TypeError as exc:
            raise OptionsError(f"model configuration: {exc}") from None
