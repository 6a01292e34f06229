"""Python API over a running BakeBot-AKG graph (`commander.BakebotCommander`) and the bakebot-send/run clients.

It depends only on the interfaces, so the web view, scripts and tests can drive the graph without installing
any node package.
"""
