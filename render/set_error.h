// The module's one way of reporting a failure: fill the caller's optional error string.
#pragma once

#include <string>
#include <utility>

namespace render {

inline void setError(std::string* error, std::string message) {
    if (error) *error = std::move(message);
}

}  // namespace render
