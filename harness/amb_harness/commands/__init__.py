"""The subcommands of amb; each module is one command with HELP, add_arguments(parser) and run(args)."""
