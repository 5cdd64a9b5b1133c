"""Exports of a domain to other planners' languages."""
