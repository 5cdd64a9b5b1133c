"""The command line: one module a subcommand, sharing one options module."""
