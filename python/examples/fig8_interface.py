"""Redraws Fig. 8 of Aubram, Savidis & Rackwitz (2015): the exact (dashed)
and the reconstructed (solid) material interface of Youngs' method on a
mesh of unit squares, the volume fractions written in the elements.

Set-up of Sect. 5.3 (Figs. 6 and 7): a 5 x 5 mesh of unit squares, the dark
material the half-plane 5 x + 4 y <= 20 (unit normal (0.780871, 0.624697)
out of it, eq. 65), so the region in the mesh is the triangle (0, 0),
(4, 0), (0, 5). The fractions are exact (eq. 68, libvof's clipping), the
interfaces those of eq. (63) and Alg. 5 (vof_reconstruct_youngs_cartesian).
One difference from the paper: libvof's ghosts beyond the mesh boundary
carry the zero-gradient value of the element they mirror, where the paper
copies the element's own value into every ghost, so the boundary elements'
slopes may differ from the paper's. The script also prints the relative
slope error E_beta = 2/pi ||beta_recon| - |beta_exact|| of Table 1.

usage: python3 fig8_interface.py [--output fig8_interface.png]
"""
import argparse
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from mmale import vof  # noqa: E402

N = 5
NORMAL = (5.0, 4.0)  # of the line 5 x + 4 y = 20, out of the material
D = 20.0


def slope_angle(normal) -> float:
    """beta = atan(s) with the slope s = -n_x / n_y of the interface."""
    return math.atan(-normal[0] / normal[1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="fig8_interface.png", help="PNG file to write")
    output = parser.parse_args().output

    mesh = vof.Mesh.rectangle(N, N, x=(0, N), y=(0, N))
    fractions = vof.polygon_fractions(mesh, [[0.0, 0.0], [D / NORMAL[0], 0.0], [0.0, D / NORMAL[1]]])
    interfaces = vof.youngs_cartesian(fractions.reshape(N, N))

    figure, axes = plt.subplots(figsize=(5.2, 5.2))
    for k in range(N + 1):
        axes.plot([0, N], [k, k], color="0.6", lw=0.8)
        axes.plot([k, k], [0, N], color="0.6", lw=0.8)
    axes.fill([0, D / NORMAL[0], 0], [0, 0, D / NORMAL[1]], color="0.85", zorder=0)
    axes.plot([0, D / NORMAL[0]], [D / NORMAL[1], 0], "k--", lw=1.2, label="exact")
    beta_exact = slope_angle(NORMAL)
    print("element  f        E_beta [%]")
    for e, f in enumerate(fractions):
        i, j = e % N, e // N
        axes.text(i + 0.5, j + 0.5, f"{f:.3f}".rstrip("0").rstrip(".") if 0 < f < 1 else f"{f:.0f}",
                  ha="center", va="center", style="italic", fontsize=9, zorder=3,
                  bbox=dict(facecolor="white", alpha=0.75, edgecolor="none", pad=1.0))
        axes.text(i + 0.06, j + 0.9, str(e + 1), fontsize=6, color="0.4")  # the paper's numbering
        if 0 < f < 1:
            (x0, y0), (x1, y1) = interfaces.segments[e]
            axes.plot([x0, x1], [y0, y1], "k-", lw=2.0, label="Youngs" if e == 3 else None)
            error = 2 / math.pi * abs(abs(slope_angle(interfaces.normals[e])) - abs(beta_exact))
            print(f"{e + 1:7d}  {f:.4f}   {100 * error:.2f}")
    axes.set_xlim(0, N)
    axes.set_ylim(0, N)
    axes.set_aspect("equal")
    axes.set_xlabel("x")
    axes.set_ylabel("y")
    axes.set_title("Exact (dashed) and Youngs (solid) interface, 5x + 4y = 20", fontsize=9)
    axes.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=2, fontsize=8, frameon=False)
    figure.tight_layout()
    figure.savefig(output, dpi=150)
    print(f"wrote {output}")


if __name__ == "__main__":
    main()
