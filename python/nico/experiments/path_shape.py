"""How a reach's path is shaped: its length against the straight chord, and whether one set of paths is more
curved than another, target by target, with the sign test of that (Figs. 5.4–5.6)."""

from __future__ import annotations

import math

import numpy as np


def path_length_ratio(path_mm: np.ndarray) -> float:
    """The path's length over its start-to-end chord (1: straight; detours and oscillation add to it)."""
    chord = np.linalg.norm(path_mm[-1] - path_mm[0])
    return float(np.sum(np.linalg.norm(np.diff(path_mm, axis=0), axis=1)) / chord) if chord > 1e-9 else 1.0


def sign_test_p(more: int, n: int) -> float:
    """One-sided sign test: the chance of ``more`` or more of ``n`` paired differences being positive when
    either sign is as likely."""
    return float(sum(math.comb(n, k) for k in range(more, n + 1)) / 2.0**n)


def more_curved(a: dict, b: dict) -> dict:
    """How many targets b's path is more curved on than a's, and the sign test's p of that."""
    more = int(np.sum(np.asarray(b["curvature"]) > np.asarray(a["curvature"])))
    n = len(a["curvature"])
    return {"fraction": more / n, "sign_test_p": sign_test_p(more, n)}


def paired_note(paired: dict) -> str:
    return (
        f"more curved on {paired['fraction']:.0%} of the targets (sign test p = {paired['sign_test_p']:.2g})"
    )
