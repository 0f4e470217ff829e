// x11_window_shot: for the real-window test. `--pid PID OUT.png` takes a screenshot of the
// mapped X11 window of process PID (by its _NET_WM_PID) from the X server; `--compare A B`
// tells whether two PNG files have the same pixels (and where they differ first).
#include <df/png.hpp>

#include <X11/Xatom.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <fmt/core.h>

#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>

namespace {

std::optional<unsigned long> window_pid(Display* display, Window window, Atom pid_atom) {
    Atom type = None;
    int format = 0;
    unsigned long count = 0;
    unsigned long after = 0;
    unsigned char* data = nullptr;
    if (XGetWindowProperty(display, window, pid_atom, 0, 1, False, XA_CARDINAL, &type, &format,
                           &count, &after, &data) != Success ||
        data == nullptr) {
        return std::nullopt;
    }
    std::optional<unsigned long> pid;
    if (type == XA_CARDINAL && format == 32 && count == 1) {
        pid = *reinterpret_cast<unsigned long*>(static_cast<void*>(data));
    }
    XFree(data);
    return pid;
}

std::optional<Window> find_window(Display* display, Window parent, Atom pid_atom,
                                  unsigned long pid) {
    if (window_pid(display, parent, pid_atom) == pid) {
        XWindowAttributes attributes;
        if (XGetWindowAttributes(display, parent, &attributes) &&
            attributes.map_state == IsViewable && attributes.width > 1) {
            return parent;
        }
    }
    Window root = 0;
    Window up = 0;
    Window* children = nullptr;
    unsigned int count = 0;
    if (!XQueryTree(display, parent, &root, &up, &children, &count)) {
        return std::nullopt;
    }
    std::optional<Window> found;
    for (unsigned int i = 0; i < count && !found; ++i) {
        found = find_window(display, children[i], pid_atom, pid);
    }
    if (children != nullptr) {
        XFree(children);
    }
    return found;
}

// The 8-bit value of a channel given by its mask in a TrueColor pixel.
std::uint32_t channel(unsigned long pixel, unsigned long mask) {
    if (mask == 0) {
        return 0;
    }
    int shift = 0;
    while (((mask >> shift) & 1UL) == 0) {
        ++shift;
    }
    const unsigned long bits = mask >> shift;
    const unsigned long value = (pixel & mask) >> shift;
    return static_cast<std::uint32_t>(value * 255UL / bits);
}

int shoot(unsigned long pid, const std::string& out) {
    Display* display = XOpenDisplay(nullptr);
    if (display == nullptr) {
        fmt::print(stderr, "x11_window_shot: cannot open the X display\n");
        return 2;
    }
    const Atom pid_atom = XInternAtom(display, "_NET_WM_PID", True);
    const std::optional<Window> window =
        pid_atom == None ? std::nullopt
                         : find_window(display, DefaultRootWindow(display), pid_atom, pid);
    if (!window) {
        fmt::print(stderr, "x11_window_shot: no mapped window of process {}\n", pid);
        XCloseDisplay(display);
        return 2;
    }
    XWindowAttributes attributes;
    XGetWindowAttributes(display, *window, &attributes);
    XImage* image = XGetImage(display, *window, 0, 0, static_cast<unsigned>(attributes.width),
                              static_cast<unsigned>(attributes.height), AllPlanes, ZPixmap);
    if (image == nullptr) {
        fmt::print(stderr, "x11_window_shot: XGetImage failed\n");
        XCloseDisplay(display);
        return 2;
    }
    df::Framebuffer shot(attributes.width, attributes.height);
    std::uint32_t* pixels = shot.data();
    for (int y = 0; y < attributes.height; ++y) {
        for (int x = 0; x < attributes.width; ++x) {
            const unsigned long p = XGetPixel(image, x, y);
            pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(attributes.width) +
                   static_cast<std::size_t>(x)] =
                0xFF000000u | (channel(p, image->red_mask) << 16) |
                (channel(p, image->green_mask) << 8) | channel(p, image->blue_mask);
        }
    }
    XDestroyImage(image);
    XCloseDisplay(display);
    df::write_png(out, shot);
    fmt::print("x11_window_shot: {}x{} window of process {} → {}\n", attributes.width,
               attributes.height, pid, out);
    return 0;
}

int compare(const std::string& a_path, const std::string& b_path) {
    const df::Framebuffer a = df::read_png(a_path);
    const df::Framebuffer b = df::read_png(b_path);
    if (a.width() != b.width() || a.height() != b.height()) {
        fmt::print("differ: {} is {}x{}, {} is {}x{}\n", a_path, a.width(), a.height(), b_path,
                   b.width(), b.height());
        return 1;
    }
    long differing = 0;
    std::optional<std::pair<int, int>> first;
    for (int r = 0; r < a.height(); ++r) {
        for (int x = 0; x < a.width(); ++x) {
            if (a.at(x, r) != b.at(x, r)) {
                ++differing;
                if (!first) {
                    first = std::pair{x, r};
                }
            }
        }
    }
    if (differing == 0) {
        fmt::print("equal: {}x{} pixels\n", a.width(), a.height());
        return 0;
    }
    fmt::print("differ: {} pixels, the first at column {} row {} ({:08x} vs {:08x})\n", differing,
               first->first, first->second, a.at(first->first, first->second),
               b.at(first->first, first->second));
    return 1;
}

} // namespace

int main(int argc, char** argv) {
    try {
        if (argc == 4 && std::string(argv[1]) == "--pid") {
            return shoot(std::strtoul(argv[2], nullptr, 10), argv[3]);
        }
        if (argc == 4 && std::string(argv[1]) == "--compare") {
            return compare(argv[2], argv[3]);
        }
    } catch (const df::PngError& error) {
        fmt::print(stderr, "x11_window_shot: {}\n", error.what());
        return 2;
    }
    fmt::print(stderr, "usage: x11_window_shot --pid PID OUT.png | --compare A.png B.png\n");
    return 2;
}
