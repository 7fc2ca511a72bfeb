# cli/: the shadegraph command line.
