"""Multi-view depth consensus: each depth map corrected by its sources' depth maps.

The network estimates each reference's depth from its own few views, so its maps of one scene
disagree where matching was hard (small baselines, little texture), and a source that saw the
same surface from a wider baseline often got it right. Here every pixel of a reference's network
map takes the median of its own depth and the depths its sources' network maps give for the same
point (:func:`~supermvs_deploy.fusion.consistency`: the pixel is projected into the source with its
own depth, the source's depth is sampled there and that 3D point re-projected into the reference),
counting a source only where its depth there lies within ``max_diff`` of the reference's (relative):
beyond that a source mostly sees another surface (an occluder, a point off the reference's edge).
Each round's map then goes through a spatial median (:func:`depth_to_window_median`): the network's
maps carry pixel-sized speckle that the views share too little of for the median across them to
remove, and noise that a wider neighbourhood averages out. First the plain median of each pixel's
5 x 5 neighbourhood (where all of it has depth), then the median of that and the depths of its
``window`` x ``window`` neighbourhood at offsets -r, -r + 2, ..., r in each direction (r = window // 2:
for 11, +-1, +-3 and +-5) that lie within ``max_diff`` of it: a
neighbour on another surface is left out, as a source is, so a wide window does not erase structures
thinner than itself or round off depth edges, as a plain median that wide does. Pixels without
depth stay without; the confidence maps are left as the network made them. The pass runs
``rounds`` times, each on the maps the round before made (the first on the network's), so a view's
map comes to draw on its sources' sources too.

Measured (bundled model, 6 sources, 2 rounds, the 5 x 5 median alone): hololens-000 median error
1.003 -> 0.848 % of the range, within 1 % 49.9 -> 54.0 %; two scenes of the held-out HoloLens frames
built the same way 1.238 -> 1.065 % and 1.132 -> 0.919 %; relief scenes 0.300 / 0.289 / 0.269 ->
0.143 / 0.148 / 0.123 % (without any window: 0.872 %, 53.3 %; 1.108, 0.972 %; 0.172 / 0.174 / 0.154 %).
The gated window of 11 (the default) on top: README, `supermvs-infer`. Fusion reads the network's maps,
refined by these only where they moved little (:data:`~supermvs_deploy.fusion.CONSENSUS_REFINE`): the
consensus makes the views' errors alike, and fused whole its maps gave clouds of lower F-score on
scenes with occlusions.

Conventions as in :mod:`supermvs_deploy.fusion`: world-to-camera extrinsics, pixel centres at
integer coordinates, depth as z in scene units, 0 = no depth.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .errors import OptionsError
from .fusion import CHECK_BLOCK, ViewMaps, mask_to_pixels, source_checks


MAX_DIFF = 0.1  # a source counts where its depth is within this share of the reference's
SOURCES = 6     # the pair list's first 6: as good as 10 on the held-out scenes after 2 rounds, 0.75x the time
ROUNDS = 2
MAX_ROUNDS = 10  # rounds beyond 2 add little (docs/EXPERIMENTS.md), each costs as much as the first
WINDOWS = (1, 3, 5, 7, 9, 11, 13, 15)
WINDOW = 11      # gated (see the module's docstring); wider measured about the same on the held-out scenes
BASE_WINDOW = 5  # the plain median a wider window is gated around
WINDOW_BLOCK = 1 << 22  # candidates a block of the gated median sorts at once (16 MB, a thread each)


@dataclass
class ConsensusOptions:
    sources: int | None = SOURCES   # sources per map (the pair list's first); None: the map's own; 0: no consensus
    max_diff: float = MAX_DIFF
    rounds: int = ROUNDS            # passes, each on the maps of the one before
    window: int = WINDOW            # each round's spatial median, window x window pixels (1: none; > 5 gated)

    def validate(self) -> "ConsensusOptions":
        if self.sources is not None and self.sources < 0:
            raise OptionsError(f"consensus sources (--consensus-sources): 0 (none) or more, got {self.sources}")
        if not 1 <= self.rounds <= MAX_ROUNDS:  # a typo's million rounds would run for days
            raise OptionsError(f"consensus rounds (--consensus-rounds): 1 to {MAX_ROUNDS}, got {self.rounds}")
        if self.window not in WINDOWS:
            raise OptionsError(f"consensus window (--consensus-window): one of {', '.join(map(str, WINDOWS))}, "
                               f"got {self.window}")
        if not (math.isfinite(self.max_diff) and self.max_diff > 0):
            raise OptionsError(f"consensus max_diff: a positive share, got {self.max_diff}")
        return self


@lru_cache
def sorting_network(n: int) -> tuple:
    """Batcher's odd-even merge sort for ``n`` items: the ``(i, j)`` pairs, ``i < j``, to compare and
    swap in order (those of the next power of two, less the ones that reach past ``n``: items there
    would be +inf and never move). 9 pairs for 5 items, 38 for 11 (a transposition sort: 10, 55)."""
    pairs, p = [], 1
    while p < n:
        k = p
        while k:
            for j in range(k % p, n - k, 2 * k):
                pairs += [(i + j, i + j + k) for i in range(min(k, n - j - k))
                          if (i + j) // (2 * p) == (i + j + k) // (2 * p)]
            k //= 2
        p *= 2
    return tuple(pairs)


def median_of_candidates(candidates) -> np.ndarray:
    """Per column of ``candidates`` ``(K, M)`` (an array, or K rows ``(M,)``; ``inf`` = none; row 0
    always finite), the median of its finite values: ``(M,)`` float32 (the mean of the middle two for
    an even count)."""
    # Few rows: a sorting network of element-wise min / max passes (a transposition sort of them was
    # 3x np.sort's speed along the short axis for 5 rows; the network needs fewer).
    rows = list(candidates)
    for i, j in sorting_network(len(rows)):
        rows[i], rows[j] = np.minimum(rows[i], rows[j]), np.maximum(rows[i], rows[j])
    z = np.stack(rows)
    k = np.isfinite(z).sum(axis=0)
    cols = np.arange(z.shape[1])
    return ((z[(k - 1) // 2, cols] + z[k // 2, cols]) * 0.5).astype(np.float32)


def depth_to_window_median(depth: np.ndarray, window: int = WINDOW, max_diff: float = MAX_DIFF,
                           threads: int | None = None) -> np.ndarray:
    """The spatial median of a consensus round (see the module's docstring) of ``depth`` ``(H, W)``,
    edges replicated: float32 ``(H, W)``. First each pixel's median over its ``min(window, 5)``-square
    neighbourhood where all of it has finite depth, elsewhere its own (0 stays 0: a neighbour without
    depth would pull the median towards 0); for ``window`` > 5, then the median of that value ``m``
    and the depths at every second pixel of the ``window`` x ``window`` neighbourhood (offsets -r,
    -r + 2, ..., r) within ``max_diff`` of ``m`` (relative). ``threads``: blocks of rows at once."""
    import cv2

    depth = np.ascontiguousarray(depth, np.float32)
    if window == 1:
        return depth.copy()
    base = min(window, BASE_WINDOW)
    whole = cv2.erode((np.isfinite(depth) & (depth > 0)).astype(np.uint8), np.ones((base, base), np.uint8),
                      borderType=cv2.BORDER_REPLICATE)
    m = np.where(whole > 0, cv2.medianBlur(depth, base), depth)
    if window <= BASE_WINDOW:
        return m
    return _gated_median(depth, m, window, max_diff, threads or len(os.sched_getaffinity(0)))


def _gated_median(depth: np.ndarray, m: np.ndarray, window: int, max_diff: float, threads: int) -> np.ndarray:
    """:func:`depth_to_window_median`'s second step: per pixel with finite ``m`` > 0 the median of
    ``m`` and the sparse neighbourhood's depths within ``max_diff`` of it; ``m`` as it is elsewhere."""
    from concurrent.futures import ThreadPoolExecutor

    r = window // 2
    h, w = depth.shape
    padded = np.pad(depth, r, mode="edge")
    offsets = [(i, j) for i in range(0, window, 2) for j in range(0, window, 2)]
    out = m.copy()
    rows = max(1, WINDOW_BLOCK // (w * (len(offsets) + 1)))

    def block(a):
        b = min(a + rows, h)
        mb = m[a:b]
        lo, hi = mb * (1 - max_diff), mb * (1 + max_diff)
        cand = np.empty((b - a, w, len(offsets) + 1), np.float32)
        cand[..., 0] = np.where(mb > 0, mb, np.inf)  # NaN and inf are never within the gate, nor a hole
        for k, (i, j) in enumerate(offsets, 1):
            s = padded[a + i:b + i, j:j + w]
            # strict, as a source's gate; no test of s > 0 needed: lo > 0 wherever m > 0, and elsewhere
            # (m 0, negative or NaN) the gate is empty and the pixel keeps m
            cand[..., k] = np.where((s > lo) & (s < hi), s, np.inf)
        cand = cand.reshape(-1, len(offsets) + 1)
        cand.sort(axis=1)
        n = np.isfinite(cand).sum(axis=1)
        px = np.arange(len(cand))
        med = ((cand[px, np.maximum(n - 1, 0) // 2] + cand[px, n // 2]) * 0.5).reshape(b - a, w)
        out[a:b] = np.where(n.reshape(b - a, w) > 0, med, mb)

    with ThreadPoolExecutor(threads) as pool:
        list(pool.map(block, range(0, h, rows)))
    return out


def depth_to_consensus(ref: ViewMaps, sources: list[ViewMaps], max_diff: float = MAX_DIFF,
                       window: int = WINDOW, threads: int | None = None) -> np.ndarray:
    """``ref``'s depth ``(H, W)`` after the consensus with ``sources`` and the ``window`` median (see the
    module's docstring): float32, 0 where ``ref`` has no depth; without sources ``ref``'s depth as it
    is. ``threads``: sources checked at once, and blocks of the window's rows (default: one a core)."""
    valid = ref.depth > 0
    if not valid.any() or not sources:
        return ref.depth.copy()
    threads = threads or len(os.sched_getaffinity(0))  # for the checks and the window alike
    pixels = mask_to_pixels(ref, valid)
    checks = source_checks(ref, sources, pixels, threads, error=False)
    fused = np.empty(len(pixels.d), np.float32)
    for a in range(0, len(pixels.d), CHECK_BLOCK):
        part = slice(a, a + CHECK_BLOCK)
        rows = [pixels.d[part]] + [np.where(diff[part] < max_diff, z[part], np.inf) for _, diff, z in checks]
        fused[part] = median_of_candidates(rows)
    out = np.zeros_like(ref.depth)
    out[valid] = fused
    return depth_to_window_median(out, window, max_diff, threads)
