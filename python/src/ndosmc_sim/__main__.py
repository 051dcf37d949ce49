"""``python -m ndosmc_sim`` runs the command line interface."""

from ndosmc_sim.cli import main

raise SystemExit(main())
