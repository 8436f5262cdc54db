#!/usr/bin/env python3
"""Writes a .feat script with about N features that overlap their neighbours, for benchmarking the
design BRep at a density that does not grow with N.

Tiles 40 x 40 x 10 on a square grid at a pitch of 35, so that each overlaps the four beside it; a
hole through every tile, and a boss on every other tile reaching into the next one's corner. Each
feature meets about as many others at any N, unlike gen_features.py, whose blocks crowd the same
floor as N grows.
"""
import math
import sys


def script(n: int) -> str:
    per_tile = 2.5  # a tile, its hole and half a boss
    side = max(1, math.ceil(math.sqrt(n / per_tile)))
    lines = ["units mm;", "param t = 10;", "block g0_0(width = 40, length = 40, height = t);"]
    count = 1
    for i in range(side):
        for j in range(side):
            if count >= n:
                break
            tile = f"g{i}_{j}"
            if (i, j) != (0, 0):
                lines.append(f"block {tile}(width = 40, length = 40, height = t);")
                lines.append(f"attach {tile}.bottom to g0_0.bottom aligned;")
                lines.append(f"position {tile}.left to g0_0.left = {35 * i};")
                lines.append(f"position {tile}.front to g0_0.front = {35 * j};")
                count += 1
            if count < n:
                lines.append(f"hole h{i}_{j}(radius = 3, height = t);")
                lines.append(f"attach h{i}_{j}.top to {tile}.top aligned;")
                lines.append(f"position h{i}_{j}.axis to {tile}.left = 15;")
                lines.append(f"position h{i}_{j}.axis to {tile}.front = 15;")
                count += 1
            if count < n and (i + j) % 2 == 0:
                lines.append(f"cylinder boss{i}_{j}(radius = 6, height = 2 * t);")
                lines.append(f"attach boss{i}_{j}.bottom to {tile}.bottom aligned;")
                lines.append(f"position boss{i}_{j}.axis to {tile}.left = 36;")
                lines.append(f"position boss{i}_{j}.axis to {tile}.front = 36;")
                count += 1
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    if len(sys.argv) != 2 or not sys.argv[1].isdigit():
        sys.exit("usage: gen_grid.py N")
    sys.stdout.write(script(int(sys.argv[1])))
