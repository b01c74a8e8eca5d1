"""How fast this machine is right now: 10⁷ additions in pure Python, alone and two at once.

The development machine is a shared 2-vCPU virtual machine whose speed drifts by up to 2×
within minutes. A timing is comparable with another only if this loop took about as long
around both. Two full cores show about the same time alone as two at once.

Run::

    python benches/calibrate_cpu.py
"""

from __future__ import annotations

import subprocess
import sys
import time

LOOP = "x = 0\nfor i in range(10_000_000):\n    x += i\n"


def _alone() -> float:
    t = time.perf_counter()
    exec(LOOP, {})
    return time.perf_counter() - t


def main() -> None:
    if len(sys.argv) > 1 and sys.argv[1] == "--child":
        print(f"{_alone():.2f}")
        return
    print(f"alone: {_alone():.2f} s")
    children = [
        subprocess.Popen([sys.executable, __file__, "--child"], stdout=subprocess.PIPE, text=True)
        for _ in range(2)
    ]
    both = [float(c.communicate()[0]) for c in children]
    print(f"two at once: {both[0]:.2f} s and {both[1]:.2f} s")


if __name__ == "__main__":
    main()
