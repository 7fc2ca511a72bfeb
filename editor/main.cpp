// shadegraph-editor [graph.json]: opens the graph (or a starter graph) in the node editor.
#include <cstdio>
#include <cstring>
#include <string>

#include "editor/app.h"
#include "editor/heap_policy.h"
#include "editor/window.h"

int main(int argc, char** argv) {
    editor::AppOptions options;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "-h") || !std::strcmp(argv[i], "--help")) {
            std::printf("usage: shadegraph-editor [--library DIR]... [graph.json]\n"
                        "Opens the graph in the node editor; with no file, a starter graph. F1 lists the shortcuts.\n"
                        "--library DIR: a node library folder (groups, node definitions), searched before\n"
                        "SHADEGRAPH_LIBRARY_PATH's folders.\n");
            return 0;
        }
        if (!std::strcmp(argv[i], "--library")) {
            if (i + 1 == argc) {
                std::fprintf(stderr, "shadegraph-editor: --library needs a folder\n");
                return 2;
            }
            options.libraries.emplace_back(argv[++i]);
            continue;
        }
        if (!options.file.empty()) {
            std::fprintf(stderr, "shadegraph-editor: one graph file at a time (got %s and %s)\n", options.file.c_str(), argv[i]);
            return 2;
        }
        options.file = argv[i];
    }

    editor::retainFreedMemory();
    std::string error;
    std::unique_ptr<editor::Window> window = editor::Window::create(1600, 1000, &error);
    if (!window) {
        std::fprintf(stderr, "shadegraph-editor: %s\n", error.c_str());
        return 3;
    }
    {
        editor::App app(*window, options);  // destroyed before the window: it holds GL objects
        while (app.frame()) {
        }
    }
    return 0;
}
