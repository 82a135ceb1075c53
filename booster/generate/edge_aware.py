"""Edge-aware (EA) module: the object-edge mask M_e and the background pixels carried with the foreground.

Paper (sec. 3.2): M_e(i) = 1 if grad_x(D')(i) > tau, else 0; "a few background pixels" beside the edges
are warped with the foreground so that the inpainter sees the object edge and does not blend the
foreground into the disoccluded background.

Exact rules used here
---------------------
* Gradient sign. With x_right = x_left - d, a foreground (larger d) moves further left than the
  background behind it, so a hole opens in the right view exactly at a foreground -> background step
  *going right* (the right border of an object). We define grad_x(D')(y, x) = D'(y, x) - D'(y, x + 1)
  (0 in the last column), which is positive at those steps, and M_e = grad_x(D') > tau. (Steps the other
  way occlude background and open no hole; they are not marked.)
* Carried pixels. For every edge pixel (y, x) of M_e with foreground disparity f = D'(y, x), the
  background pixels (y, x + j), j = 1..width, whose own disparity is < f - tau, are warped a second
  time with disparity f (the largest such f if several edges reach them). They then land right beside
  the warped foreground edge, i.e. inside the hole, on its foreground side.
* Priority. The carried copies only fill pixels that are still holes after the normal warp; they never
  overwrite a pixel that the real scene reaches. (A copy that lands past the hole is simply dropped.)
  The ground-truth disparity D' of the left view is unchanged: EA only changes what the right image
  shows inside holes, so the hole the inpainter must fill is now bordered by background on both sides.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from booster.generate.warp import WarpResult, forward_warp


def horizontal_drop(disp: np.ndarray) -> np.ndarray:
    """(H, W) float32 D'(x) - D'(x+1); last column 0."""
    d = np.asarray(disp, np.float32)
    g = np.zeros_like(d)
    g[:, :-1] = d[:, :-1] - d[:, 1:]
    return g


def edge_mask(disp: np.ndarray, tau: float) -> np.ndarray:
    """M_e: (H, W) bool, True at foreground pixels whose right neighbour is > tau px further away."""
    return horizontal_drop(disp) > tau


def carried_disparity(disp: np.ndarray, me: np.ndarray, width: int, tau: float) -> np.ndarray:
    """(H, W) float32: the foreground disparity each carried background pixel is warped with (0 = not carried)."""
    d = np.asarray(disp, np.float32)
    h, w = d.shape
    fg = np.where(me, d, 0.0).astype(np.float32)  # (H, W) foreground disparity at edge pixels
    carry = np.zeros_like(d)
    for j in range(1, int(width) + 1):  # loop over the few carried offsets only (width ~ 1..5)
        if j >= w:
            break
        cand = np.zeros_like(d)
        cand[:, j:] = fg[:, :-j]  # edge at x - j proposes its disparity to pixel x
        is_bg = (cand > 0) & (d < cand - tau)
        carry = np.where(is_bg & (cand > carry), cand, carry)
    return carry


@dataclass
class EAWarpResult:
    right: np.ndarray  # (H, W, 3) warped right view, holes 0 (after carried pixels filled some)
    holes: np.ndarray  # (H, W) bool, holes left for the inpainter
    holes_plain: np.ndarray  # (H, W) bool, holes of the plain warp (before EA)
    nonocc: np.ndarray  # (H, W) bool, left pixels visible in the right view (plain warp)
    edge: np.ndarray  # (H, W) bool, M_e
    carried: np.ndarray  # (H, W) bool, left pixels carried with the foreground


def warp_with_edges(image: np.ndarray, disp: np.ndarray, tau: float, width: int, ea: bool = True,
                    eps: float = 0.5, backend: str = "auto") -> EAWarpResult:
    """Forward warp, then (if ``ea``) fill holes from background pixels carried with the foreground.

    ``backend`` as for :func:`~booster.generate.warp.forward_warp`. With the compiled kernel the whole
    edge-aware warp is one row loop (:func:`booster.generate.warp_kernel.ea_warp_rows`: M_e, the carry
    and the carried splat inside it); the numpy path composes :func:`edge_mask`,
    :func:`carried_disparity` and a second :func:`forward_warp` of the carried pixels. Both give the
    same masks, and the kernel the same colours as its own two-warp composition.
    """
    from booster.generate import warp_kernel

    img = np.asarray(image)
    d = np.asarray(disp, np.float32)
    kernel_dtype = img.dtype.kind in "ui" or img.dtype in (np.float32, np.float64)
    kernel_ok = img.ndim == 3 and img.shape[:2] == d.shape and kernel_dtype
    use_kernel = ea and width > 0 and kernel_ok and (backend == "kernel"
                                                     or (backend == "auto" and warp_kernel.available()))
    if use_kernel:
        h, w = d.shape
        right = np.empty(img.shape, img.dtype)
        holes, holes_plain, nonocc, edge, carried = (np.empty((h, w), bool) for _ in range(5))
        warp_kernel.ea_warp_rows(np.ascontiguousarray(img), np.ascontiguousarray(d), eps, tau, width, right, holes,
                                 holes_plain, nonocc, edge, carried)
        return EAWarpResult(right, holes, holes_plain, nonocc, edge, carried)
    plain: WarpResult = forward_warp(image, disp, eps=eps, backend=backend)
    me = edge_mask(disp, tau)
    if not ea or width <= 0 or not me.any():
        return EAWarpResult(plain.right, plain.holes, plain.holes, plain.nonocc, me, np.zeros_like(me))
    carry = carried_disparity(disp, me, width, tau)
    carried = carry > 0
    extra = forward_warp(image, carry, valid=carried, eps=eps, backend=backend)
    fill = plain.holes & ~extra.holes
    right = plain.right.copy()
    right[fill] = extra.right[fill]
    return EAWarpResult(right, plain.holes & ~fill, plain.holes, plain.nonocc, me, carried)
