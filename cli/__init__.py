"""Command-line interface: thin click commands that parse, build options and call the library."""
