// xdnd_drop NAME X Y URI: drops URI onto the top-level X window called NAME, at root position
// (X, Y), the way a file manager does (the XDND protocol, version 5): XdndEnter offering
// text/uri-list, XdndPosition, then on XdndStatus accepting it XdndDrop, then serves the
// XdndSelection as the URI list and waits for XdndFinished. Exit 0 when the target finished
// with the drop accepted, 1 with the reason on stderr otherwise (10 seconds at most).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>

#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

namespace {

struct Atoms {
    Atom aware, enter, position, status, drop, finished, selection, copy, uri_list;
    explicit Atoms(Display* d)
        : aware(XInternAtom(d, "XdndAware", False)), enter(XInternAtom(d, "XdndEnter", False)),
          position(XInternAtom(d, "XdndPosition", False)), status(XInternAtom(d, "XdndStatus", False)),
          drop(XInternAtom(d, "XdndDrop", False)), finished(XInternAtom(d, "XdndFinished", False)),
          selection(XInternAtom(d, "XdndSelection", False)), copy(XInternAtom(d, "XdndActionCopy", False)),
          uri_list(XInternAtom(d, "text/uri-list", False)) {}
};

int fail(const std::string& why) {
    std::fprintf(stderr, "xdnd_drop: %s\n", why.c_str());
    return 1;
}

/// The window below `w` (or `w`) named `name` that says it takes XDND drops, else None.
Window find_target(Display* d, Window w, const char* name, Atom aware) {
    char* title = nullptr;
    if (XFetchName(d, w, &title) != 0 && title != nullptr) {
        const bool match = std::strcmp(title, name) == 0;
        XFree(title);
        Atom type = None;
        int format = 0;
        unsigned long items = 0, left = 0;
        unsigned char* data = nullptr;
        if (match && XGetWindowProperty(d, w, aware, 0, 1, False, XA_ATOM, &type, &format, &items, &left, &data) == Success) {
            if (data != nullptr) XFree(data);
            if (items == 1) return w;
        }
    }
    Window root = None, parent = None, *children = nullptr;
    unsigned int count = 0;
    if (XQueryTree(d, w, &root, &parent, &children, &count) == 0) return None;
    Window found = None;
    for (unsigned int i = 0; i < count && found == None; ++i) found = find_target(d, children[i], name, aware);
    if (children != nullptr) XFree(children);
    return found;
}

void send_message(Display* d, Window to, Atom type, long l0, long l1, long l2, long l3, long l4) {
    XEvent e;
    std::memset(&e, 0, sizeof e);
    e.xclient.type = ClientMessage;
    e.xclient.display = d;
    e.xclient.window = to;
    e.xclient.message_type = type;
    e.xclient.format = 32;
    e.xclient.data.l[0] = l0;
    e.xclient.data.l[1] = l1;
    e.xclient.data.l[2] = l2;
    e.xclient.data.l[3] = l3;
    e.xclient.data.l[4] = l4;
    XSendEvent(d, to, False, NoEventMask, &e);
    XFlush(d);
}

/// The target asks for the selection: the URI list goes into its property.
void serve_selection(Display* d, const XSelectionRequestEvent& r, const Atoms& atoms, const std::string& list) {
    XEvent reply;
    std::memset(&reply, 0, sizeof reply);
    reply.xselection.type = SelectionNotify;
    reply.xselection.display = d;
    reply.xselection.requestor = r.requestor;
    reply.xselection.selection = r.selection;
    reply.xselection.target = r.target;
    reply.xselection.time = r.time;
    reply.xselection.property = None;
    if (r.target == atoms.uri_list && r.property != None) {
        XChangeProperty(d, r.requestor, r.property, atoms.uri_list, 8, PropModeReplace,
                        reinterpret_cast<const unsigned char*>(list.data()), static_cast<int>(list.size()));
        reply.xselection.property = r.property;
    }
    XSendEvent(d, r.requestor, False, NoEventMask, &reply);
    XFlush(d);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 5) return fail("usage: xdnd_drop NAME X Y URI");
    Display* d = XOpenDisplay(nullptr);
    if (d == nullptr) return fail("cannot open the display");
    const Atoms atoms(d);
    const Window root = DefaultRootWindow(d);
    const Window target = find_target(d, root, argv[1], atoms.aware);
    if (target == None) return fail(std::string("no XDND-aware window named '") + argv[1] + "'");
    const Window source = XCreateSimpleWindow(d, root, 0, 0, 1, 1, 0, 0, 0);
    XSetSelectionOwner(d, atoms.selection, source, CurrentTime);
    const std::string list = std::string(argv[4]) + "\r\n";
    const long x = std::atol(argv[2]), y = std::atol(argv[3]);
    const long me = static_cast<long>(source);

    send_message(d, target, atoms.enter, me, 5L << 24, static_cast<long>(atoms.uri_list), 0, 0);
    send_message(d, target, atoms.position, me, 0, (x << 16) | y, CurrentTime, static_cast<long>(atoms.copy));
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    bool dropped = false;
    while (std::chrono::steady_clock::now() < deadline) {
        if (XPending(d) == 0) {
            struct timespec pause{0, 10 * 1000 * 1000};
            nanosleep(&pause, nullptr);
            continue;
        }
        XEvent e;
        XNextEvent(d, &e);
        if (e.type == SelectionRequest) {
            serve_selection(d, e.xselectionrequest, atoms, list);
        } else if (e.type == ClientMessage && e.xclient.message_type == atoms.status && !dropped) {
            if ((e.xclient.data.l[1] & 1) == 0) return fail("the window refused the drop (XdndStatus without accept)");
            send_message(d, target, atoms.drop, me, 0, CurrentTime, 0, 0);
            dropped = true;
        } else if (e.type == ClientMessage && e.xclient.message_type == atoms.finished) {
            if (!dropped) return fail("XdndFinished before the drop");
            if ((e.xclient.data.l[1] & 1) == 0) return fail("the window did not take the drop (XdndFinished without accept)");
            XCloseDisplay(d);
            return 0;
        }
    }
    return fail(dropped ? "no XdndFinished after the drop" : "no XdndStatus after XdndPosition");
}
