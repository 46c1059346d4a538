"""``python -m masc`` runs the command-line interface."""

import signal
import sys


def _stopped_while_starting(signum: int, frame: object) -> None:
    """SIGINT/SIGTERM while the CLI is still importing: nothing has been written yet."""
    sys.stderr.write("interrupted: nothing written\n")
    raise SystemExit(128 + signum)


for _sig in (signal.SIGINT, signal.SIGTERM):
    signal.signal(_sig, _stopped_while_starting)

from masc.cli.main import main  # noqa: E402  (after the handlers: the imports take seconds)

main()
