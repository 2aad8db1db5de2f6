// x_click X Y: a left click at root position (X, Y) of the X display, as a mouse makes it: the
// pointer is moved there (XWarpPointer, so the window below gets a real pointer motion), then
// button 1 is pressed and released on the window below it (sent as events, since a server
// without the XTEST extension cannot press a button itself). Exit 0, or 1 with the reason.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <X11/Xlib.h>

namespace {

int fail(const std::string& why) {
    std::fprintf(stderr, "x_click: %s\n", why.c_str());
    return 1;
}

/// Button 1 pressed or released at root (x, y) on `target`, at its own coordinates (tx, ty).
void send_button(Display* d, Window root, Window target, int x, int y, int tx, int ty, bool press) {
    XEvent e;
    std::memset(&e, 0, sizeof e);
    e.xbutton.type = press ? ButtonPress : ButtonRelease;
    e.xbutton.display = d;
    e.xbutton.window = target;
    e.xbutton.root = root;
    e.xbutton.time = CurrentTime;
    e.xbutton.x = tx;
    e.xbutton.y = ty;
    e.xbutton.x_root = x;
    e.xbutton.y_root = y;
    e.xbutton.state = press ? 0 : Button1Mask;
    e.xbutton.button = Button1;
    e.xbutton.same_screen = True;
    XSendEvent(d, target, True, press ? ButtonPressMask : ButtonReleaseMask, &e);
    XFlush(d);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) return fail("usage: x_click X Y");
    const int x = std::atoi(argv[1]), y = std::atoi(argv[2]);
    Display* d = XOpenDisplay(nullptr);
    if (d == nullptr) return fail("cannot open the display");
    const Window root = DefaultRootWindow(d);
    XWarpPointer(d, None, root, 0, 0, 0, 0, x, y);
    XSync(d, False);
    // The window below the pointer, and the pointer in its coordinates.
    Window target = root, child = None;
    int tx = x, ty = y;
    while (XTranslateCoordinates(d, root, target, x, y, &tx, &ty, &child) && child != None) target = child;
    if (target == root) return fail("no window at " + std::to_string(x) + "," + std::to_string(y));
    send_button(d, root, target, x, y, tx, ty, true);
    send_button(d, root, target, x, y, tx, ty, false);
    XCloseDisplay(d);
    return 0;
}
