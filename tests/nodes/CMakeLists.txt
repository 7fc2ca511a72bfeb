# tests/nodes/: the procedural and shading node library: definitions against the catalogue, examples, stage helpers.
shadegraph_test(node_tests nodes node_library_test.cpp)
