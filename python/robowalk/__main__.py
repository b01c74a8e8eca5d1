"""``python -m robowalk``: the robowalk command line (see :mod:`robowalk.cli`)."""

import sys

try:
    from robowalk.cli import main
except KeyboardInterrupt:  # Ctrl-C while the package is still loading
    sys.stderr.write("\nrobowalk: interrupted\n")
    raise SystemExit(130) from None

raise SystemExit(main())
