#!/usr/bin/env python3
"""Writes a .feat script with N features for benchmarking `featc check`.

A root block, then rows of blocks each standing on the previous one (every
feature attached and fully positioned, so the placement solver does its full
work), with a parameter per row and a hole through every fourth block.
"""
import sys


def script(n: int) -> str:
    lines = ["units mm;", "param t = 10;", "block b0(width = 1000, length = 1000, height = t);"]
    count = 1
    i = 0
    while count < n:
        i += 1
        lines.append(f"param w{i} = 20 + {i % 7};")
        lines.append(f"block b{i}(width = w{i}, length = w{i} + 5, height = t / 2 + {i % 3});")
        parent = f"b{i - 1}" if i % 10 else "b0"
        lines.append(f"attach b{i}.bottom to {parent}.top;")
        lines.append(f"position b{i}.left to b0.left = {(i * 37) % 900};")
        lines.append(f"position b{i}.front to b0.front = {(i * 53) % 900};")
        count += 1
        if count < n and i % 4 == 0:
            lines.append(f"hole h{i}(radius = 2, height = b{i}.height);")
            lines.append(f"attach h{i}.top to b{i}.top aligned;")
            lines.append(f"position h{i}.axis to b{i}.left = 5;")
            lines.append(f"position h{i}.axis to b{i}.front = 5;")
            count += 1
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.stdout.write(script(int(sys.argv[1]) if len(sys.argv) > 1 else 500))
