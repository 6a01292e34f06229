"""Corpus runs on Ray (or in process): sharded, resumable, restarted workers; bakebot-batch."""
