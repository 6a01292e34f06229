"""Bring-up of the BakeBot-AKG graph: launch files, a launch-less runner, the MCAP recorder and command-line clients."""
