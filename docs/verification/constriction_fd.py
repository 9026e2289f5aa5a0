#!/usr/bin/env python3
"""Independent check of the strip constriction formula used by tests/thermal/test_constriction.

One half-plane (conductivity k = 1) heated by h = 1 through periodic isothermal strips |x| < a
of period lam (the rest of the surface insulated): far from the surface the temperature is
h (y + C). The conformal-map solution gives C = (lam/pi) ln(1/sin(pi a/lam)). Here the
half period [0, lam/2] x [0, H] is solved by second-order finite differences (cell-centred in
x with mirror ends, nodes in y, phi = 0 on the strip, flux h at y = H) at three spacings; the
error is first order in the spacing (the flux is singular at the strip's edge).

    python3 docs/verification/constriction_fd.py
prints C at h = 0.1, 0.05, 0.025, the Richardson extrapolation and the closed form.
"""
import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spl

LAM, A, H, Q = 10.0, 2.5, 10.0, 1.0


def solve(h):
    nx, ny = int(round(LAM / 2 / h)), int(round(H / h))
    idx = lambda i, j: j * nx + i
    rows, cols, vals = [], [], []
    b = np.zeros(nx * (ny + 1))
    xc = (np.arange(nx) + 0.5) * h
    for j in range(ny + 1):
        for i in range(nx):
            r = idx(i, j)
            if j == 0 and xc[i] < A:  # the isothermal strip
                rows.append(r), cols.append(r), vals.append(1.0)
                continue
            diag = 0.0
            for ii in (i - 1, i + 1):  # mirror ends: missing neighbours drop out
                if 0 <= ii < nx:
                    rows.append(r), cols.append(idx(ii, j)), vals.append(1.0)
                    diag -= 1.0
            # y: ghost nodes mirror at y = 0 (insulated gap) and carry the flux at y = H
            down = 0.0 if j == 0 else (2.0 if j == ny else 1.0)
            up = 0.0 if j == ny else (2.0 if j == 0 else 1.0)
            if down:
                rows.append(r), cols.append(idx(i, j - 1)), vals.append(down)
            if up:
                rows.append(r), cols.append(idx(i, j + 1)), vals.append(up)
            diag -= down + up
            if j == ny:
                b[r] -= 2.0 * Q * h
            rows.append(r), cols.append(r), vals.append(diag)
    M = sp.csr_matrix((vals, (rows, cols)), shape=(len(b), len(b)))
    phi = spl.spsolve(M.tocsc(), b)
    return phi[idx(0, ny) : idx(0, ny) + nx].mean() - Q * H


if __name__ == "__main__":
    c = [solve(h) for h in (0.1, 0.05, 0.025)]
    for h, v in zip((0.1, 0.05, 0.025), c):
        print(f"h = {h:5.3f}: C = {v:.5f}")
    print(f"Richardson (first order): {2 * c[2] - c[1]:.5f}")
    print(f"closed form (lam/pi) ln(1/sin(pi a/lam)) = {LAM / np.pi * np.log(1 / np.sin(np.pi * A / LAM)):.5f}")
