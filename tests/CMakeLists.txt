# tests/: GoogleTest suites under CTest, labelled per module.
