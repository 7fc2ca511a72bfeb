// The one EGL context a GL benchmark program draws in, made on first use (null, with the reason on
// stderr, when there is none).
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "render/egl_context.h"

namespace bench {

inline render::EglContext* glContext() {
    static std::unique_ptr<render::EglContext> context = [] {
        std::string error;
        auto made = render::EglContext::create(&error);
        if (!made) std::fprintf(stderr, "no EGL context: %s\n", error.c_str());
        return made;
    }();
    return context.get();
}

}  // namespace bench
