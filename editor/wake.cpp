// The wake handler, behind a mutex since workers call it while the window may replace it.
#include "editor/wake.h"

#include <mutex>

namespace editor {

namespace {

std::mutex& handlerMutex() {
    static std::mutex mutex;
    return mutex;
}

std::function<void()>& handler() {
    static std::function<void()> h;
    return h;
}

double& frameRequest() {
    static double seconds = -1.0;
    return seconds;
}

}  // namespace

void requestFrameWithin(double seconds) {
    std::lock_guard<std::mutex> lock(handlerMutex());
    double& r = frameRequest();
    if (r < 0.0 || seconds < r) r = seconds;
}

double takeFrameRequest() {
    std::lock_guard<std::mutex> lock(handlerMutex());
    const double r = frameRequest();
    frameRequest() = -1.0;
    return r;
}

void setWakeHandler(std::function<void()> h) {
    std::lock_guard<std::mutex> lock(handlerMutex());
    handler() = std::move(h);
}

void wakeMainLoop() {
    std::lock_guard<std::mutex> lock(handlerMutex());
    if (handler()) handler()();
}

}  // namespace editor
