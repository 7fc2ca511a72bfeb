// Drops files on the X window under a screen position the way a file manager does: the source side
// of the XDND protocol (freedesktop.org, version 5) over the X server, so that the editor's GLFW
// window gets a real drop. xdotool moves and clicks but cannot drag data between programs.
//
//   xdnd_drop X Y FILE...    exit 0 once the target has taken the drop and said it is finished
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include <X11/Xatom.h>
#include <X11/Xlib.h>

namespace {

constexpr long kVersion = 5;

// The window under (x, y) that says it takes drops (XdndAware), looking from the root down.
Window dropTarget(Display* display, int x, int y) {
    const Atom aware = XInternAtom(display, "XdndAware", False);
    Window at = DefaultRootWindow(display);
    for (int depth = 0; depth < 16; ++depth) {
        Atom type = None;
        int format = 0;
        unsigned long count = 0, after = 0;
        unsigned char* data = nullptr;
        if (XGetWindowProperty(display, at, aware, 0, 1, False, AnyPropertyType, &type, &format, &count, &after, &data) ==
                Success &&
            data) {
            XFree(data);
            if (count > 0) return at;
        }
        Window child = None;
        int cx = 0, cy = 0;
        if (!XTranslateCoordinates(display, DefaultRootWindow(display), at, x, y, &cx, &cy, &child) || child == None)
            return None;
        at = child;
    }
    return None;
}

void sendMessage(Display* display, Window target, Atom type, long l0, long l1, long l2, long l3, long l4) {
    XEvent e{};
    e.xclient.type = ClientMessage;
    e.xclient.display = display;
    e.xclient.window = target;
    e.xclient.message_type = type;
    e.xclient.format = 32;
    e.xclient.data.l[0] = l0;
    e.xclient.data.l[1] = l1;
    e.xclient.data.l[2] = l2;
    e.xclient.data.l[3] = l3;
    e.xclient.data.l[4] = l4;
    XSendEvent(display, target, False, NoEventMask, &e);
    XFlush(display);
}

int fail(const char* why) {
    std::fprintf(stderr, "xdnd_drop: %s\n", why);
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 4) return fail("usage: xdnd_drop X Y FILE...");
    const int x = std::atoi(argv[1]), y = std::atoi(argv[2]);
    std::string uris;
    for (int i = 3; i < argc; ++i) uris += "file://" + std::filesystem::absolute(argv[i]).string() + "\r\n";

    Display* display = XOpenDisplay(nullptr);
    if (!display) return fail("cannot open the display");
    const Window target = dropTarget(display, x, y);
    if (target == None) return fail("no window that takes drops under the position");
    // The drag's own window: it owns the selection the data is read from and gets the replies.
    const Window source = XCreateSimpleWindow(display, DefaultRootWindow(display), 0, 0, 1, 1, 0, 0, 0);
    auto atom = [&](const char* name) { return XInternAtom(display, name, False); };
    const Atom selection = atom("XdndSelection"), uriList = atom("text/uri-list"), copy = atom("XdndActionCopy");
    XSetSelectionOwner(display, selection, source, CurrentTime);

    sendMessage(display, target, atom("XdndEnter"), static_cast<long>(source), kVersion << 24, static_cast<long>(uriList),
                None, None);
    sendMessage(display, target, atom("XdndPosition"), static_cast<long>(source), 0, (x << 16) | y, CurrentTime,
                static_cast<long>(copy));
    bool dropped = false;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < deadline) {
        while (XPending(display)) {
            XEvent e;
            XNextEvent(display, &e);
            if (e.type == ClientMessage && e.xclient.message_type == atom("XdndStatus")) {
                if (!(e.xclient.data.l[1] & 1)) return fail("the window refused the drop");
                if (!dropped) {
                    sendMessage(display, target, atom("XdndDrop"), static_cast<long>(source), 0, CurrentTime, 0, 0);
                    dropped = true;
                }
            } else if (e.type == SelectionRequest) {
                // The target asks for the data: the URI list, into the property it names.
                const XSelectionRequestEvent& request = e.xselectionrequest;
                XEvent reply{};
                reply.xselection.type = SelectionNotify;
                reply.xselection.requestor = request.requestor;
                reply.xselection.selection = request.selection;
                reply.xselection.target = request.target;
                reply.xselection.time = request.time;
                reply.xselection.property = None;
                if (request.target == uriList) {
                    XChangeProperty(display, request.requestor, request.property, uriList, 8, PropModeReplace,
                                    reinterpret_cast<const unsigned char*>(uris.data()), static_cast<int>(uris.size()));
                    reply.xselection.property = request.property;
                }
                XSendEvent(display, request.requestor, False, NoEventMask, &reply);
                XFlush(display);
            } else if (e.type == ClientMessage && e.xclient.message_type == atom("XdndFinished")) {
                XDestroyWindow(display, source);
                XCloseDisplay(display);
                return 0;
            }
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return fail(dropped ? "the window never said the drop was finished" : "the window never answered");
}
