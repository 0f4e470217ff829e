// The key and click queues and the parsers of DFBGI_KEYS and DFBGI_MOUSE.
#include "input.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <utility>

namespace df::bgi {

namespace {

constexpr int wm_mousemove = 0x0200;
constexpr int wm_lbuttondown = 0x0201;
constexpr int wm_lbuttonup = 0x0202;
constexpr int wm_rbuttondown = 0x0204;
constexpr int wm_rbuttonup = 0x0205;
constexpr int wm_mbuttondown = 0x0207;
constexpr int wm_mbuttonup = 0x0208;

struct NamedKey {
    std::string_view name;
    int code; // the ASCII code, or the scan code of an extended key
    bool extended;
};

constexpr std::array<NamedKey, 25> named_keys{{
    {"ENTER", 13, false},    {"ESC", 27, false}, {"SPACE", 32, false}, {"TAB", 9, false},
    {"BACKSPACE", 8, false}, {"UP", 72, true},   {"DOWN", 80, true},   {"LEFT", 75, true},
    {"RIGHT", 77, true},     {"HOME", 71, true}, {"END", 79, true},    {"PGUP", 73, true},
    {"PGDN", 81, true},      {"INS", 82, true},  {"DEL", 83, true},    {"F1", 59, true},
    {"F2", 60, true},        {"F3", 61, true},   {"F4", 62, true},     {"F5", 63, true},
    {"F6", 64, true},        {"F7", 65, true},   {"F8", 66, true},     {"F9", 67, true},
    {"F10", 68, true},
}};

int hex_digit(char c) {
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    return -1;
}

template <class Int>
bool parse_int(std::string_view text, Int& value) {
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    return result.ec == std::errc{} && result.ptr == text.data() + text.size();
}

std::pair<int, int> kinds_of(Button button) {
    switch (button) {
    case Button::Left:
        return {wm_lbuttondown, wm_lbuttonup};
    case Button::Right:
        return {wm_rbuttondown, wm_rbuttonup};
    case Button::Middle:
        return {wm_mbuttondown, wm_mbuttonup};
    case Button::None:
        break;
    }
    return {wm_mousemove, wm_mousemove};
}

} // namespace

std::optional<std::vector<Key>> parse_keys(std::string_view script, std::string& message) {
    std::vector<Key> keys;
    std::uint64_t at = 0;
    std::size_t i = 0;
    const auto fail = [&](std::string text) {
        message = "DFBGI_KEYS: " + text + " at position " + std::to_string(i);
        return std::nullopt;
    };
    while (i < script.size()) {
        const char c = script[i];
        if (c == '\\') {
            if (i + 1 >= script.size()) {
                return fail("a lone backslash");
            }
            const char e = script[i + 1];
            int code = -1;
            std::size_t length = 2;
            switch (e) {
            case 'n':
                code = '\n';
                break;
            case 'r':
                code = '\r';
                break;
            case 't':
                code = '\t';
                break;
            case 'e':
                code = 27;
                break;
            case '\\':
                code = '\\';
                break;
            case 'x':
                if (i + 3 < script.size() + 0 && hex_digit(script[i + 2]) >= 0 &&
                    hex_digit(script[i + 3]) >= 0) {
                    code = hex_digit(script[i + 2]) * 16 + hex_digit(script[i + 3]);
                    length = 4;
                }
                break;
            default:
                break;
            }
            if (code < 0) {
                return fail("an unknown escape");
            }
            keys.push_back({code, at});
            i += length;
            continue;
        }
        if (c == '{') {
            const std::size_t close = script.find('}', i);
            if (close == std::string_view::npos) {
                return fail("a '{' without '}'");
            }
            const std::string_view name = script.substr(i + 1, close - i - 1);
            if (name.starts_with("WAIT:")) {
                std::uint64_t ms = 0;
                if (!parse_int(name.substr(5), ms)) {
                    return fail("a bad {WAIT:ms}");
                }
                at += ms;
            } else {
                const auto found = std::find_if(named_keys.begin(), named_keys.end(),
                                                [&](const NamedKey& k) { return k.name == name; });
                if (found == named_keys.end()) {
                    return fail("an unknown key name {" + std::string(name) + "}");
                }
                if (found->extended) {
                    keys.push_back({0, at});
                }
                keys.push_back({found->code, at});
            }
            i = close + 1;
            continue;
        }
        keys.push_back({static_cast<unsigned char>(c), at});
        ++i;
    }
    return keys;
}

std::optional<std::vector<Click>> parse_clicks(std::string_view script, std::string& message) {
    std::vector<Click> clicks;
    std::size_t start = 0;
    while (start < script.size()) {
        std::size_t end = script.find(';', start);
        if (end == std::string_view::npos) {
            end = script.size();
        }
        const std::string_view item = script.substr(start, end - start);
        start = end + 1;
        if (item.empty()) {
            continue;
        }
        const std::size_t comma1 = item.find(',');
        const std::size_t comma2 =
            comma1 == std::string_view::npos ? comma1 : item.find(',', comma1 + 1);
        Click click;
        int button = 1;
        if (comma1 == std::string_view::npos || !parse_int(item.substr(0, comma1), click.x) ||
            !parse_int(item.substr(comma1 + 1, comma2 == std::string_view::npos
                                                   ? std::string_view::npos
                                                   : comma2 - comma1 - 1),
                       click.y) ||
            (comma2 != std::string_view::npos && !parse_int(item.substr(comma2 + 1), button)) ||
            (button != 0 && button != 1 && button != 2 && button != 4)) {
            message = "DFBGI_MOUSE: \"" + std::string(item) +
                      "\" is not x,y,b (b: 1 left, 2 right, 4 middle, 0 a move)";
            return std::nullopt;
        }
        click.button = static_cast<Button>(button);
        clicks.push_back(click);
    }
    return clicks;
}

std::optional<int> InputQueue::pop_key(std::uint64_t now_ms) {
    if (!key_ready(now_ms)) {
        return std::nullopt;
    }
    const int code = keys_.front().code;
    keys_.pop_front();
    return code;
}

int mouse_kind_index(int kind) {
    return kind >= wm_mousemove && kind <= wm_mousemove + 9 ? kind - wm_mousemove : -1;
}

void InputQueue::push_click(const Click& click) {
    const auto [down, up] = kinds_of(click.button);
    add_event({down, click.x, click.y});
    if (up != down) {
        add_event({up, click.x, click.y});
    }
}

void InputQueue::push_mouse_event(const MouseEvent& event) {
    add_event(event);
}

void InputQueue::add_event(const MouseEvent& event) {
    // Moves are kept only as the latest one, and the queues are bounded, so that queues nobody
    // reads cannot grow.
    constexpr std::size_t limit = 4096;
    if (event.kind == wm_mousemove) {
        clear_events(wm_mousemove);
        if (!unhandled_.empty() && unhandled_.back().kind == wm_mousemove) {
            unhandled_.pop_back();
        }
    }
    if (queued(event.kind) && events_.size() < limit) {
        events_.push_back(event);
    }
    if (unhandled_.size() < limit) {
        unhandled_.push_back(event);
    }
}

void InputQueue::set_queued(int kind, bool queued) {
    const int index = mouse_kind_index(kind);
    if (index < 0) {
        return;
    }
    const unsigned bit = 1u << static_cast<unsigned>(index);
    not_queued_ = queued ? not_queued_ & ~bit : not_queued_ | bit;
    if (!queued) {
        clear_events(kind);
    }
}

bool InputQueue::queued(int kind) const {
    const int index = mouse_kind_index(kind);
    return index < 0 || (not_queued_ & (1u << static_cast<unsigned>(index))) == 0;
}

std::optional<MouseEvent> InputQueue::pop_unhandled() {
    if (unhandled_.empty()) {
        return std::nullopt;
    }
    const MouseEvent event = unhandled_.front();
    unhandled_.pop_front();
    return event;
}

bool InputQueue::has_event(int kind) const {
    return std::any_of(events_.begin(), events_.end(),
                       [&](const MouseEvent& e) { return e.kind == kind; });
}

std::optional<MouseEvent> InputQueue::pop_event(int kind) {
    const auto found = std::find_if(events_.begin(), events_.end(),
                                    [&](const MouseEvent& e) { return e.kind == kind; });
    if (found == events_.end()) {
        return std::nullopt;
    }
    const MouseEvent event = *found;
    events_.erase(found);
    return event;
}

void InputQueue::clear_events(int kind) {
    std::erase_if(events_, [&](const MouseEvent& e) { return e.kind == kind; });
}

std::optional<Click> InputQueue::pop_click() {
    for (auto it = events_.begin(); it != events_.end(); ++it) {
        Button button = Button::None;
        if (it->kind == wm_lbuttondown) {
            button = Button::Left;
        } else if (it->kind == wm_rbuttondown) {
            button = Button::Right;
        } else if (it->kind == wm_mbuttondown) {
            button = Button::Middle;
        } else {
            continue;
        }
        const Click click{it->x, it->y, button};
        const int up = kinds_of(button).second;
        it = events_.erase(it);
        const auto release =
            std::find_if(it, events_.end(), [&](const MouseEvent& e) { return e.kind == up; });
        if (release != events_.end()) {
            events_.erase(release);
        }
        return click;
    }
    return std::nullopt;
}

bool InputQueue::clicks_empty() const {
    return std::none_of(events_.begin(), events_.end(), [](const MouseEvent& e) {
        return e.kind == wm_lbuttondown || e.kind == wm_rbuttondown || e.kind == wm_mbuttondown;
    });
}

} // namespace df::bgi
