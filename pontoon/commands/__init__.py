"""Sub-commands of the pontoon command line (see pontoon/cli.py)."""
