"""The one run loop, run folders, and what every toolbox shares to run, record and report."""
