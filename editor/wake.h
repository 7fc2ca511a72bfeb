// Waking the UI loop from another thread: the editor sleeps in its event wait while nothing
// changes, so work that finishes elsewhere (a render, a texture read) says so here.
#pragma once

#include <functional>

namespace editor {

// Installed by the window (posting an empty event); none in headless tests.
void setWakeHandler(std::function<void()> handler);
// Safe from any thread; does nothing without a handler.
void wakeMainLoop();

// Something drawn this frame changes by itself (a file being read): the loop should run another
// frame within `seconds`. takeFrameRequest() returns the smallest such wait asked for since it
// was last called (or a negative number when none was), and forgets it.
void requestFrameWithin(double seconds);
double takeFrameRequest();

}  // namespace editor
