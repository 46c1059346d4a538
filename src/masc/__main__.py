"""``python -m masc`` runs the command-line interface."""

from masc.cli.main import main

main()
