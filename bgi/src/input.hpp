// The BGI runtime's input: the key queue (DOS codes: ASCII, or 0 then a scan code), the mouse
// click queue, and the parsers of the scripted input (DFBGI_KEYS, DFBGI_MOUSE).
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace df::bgi {

// One scripted or typed key: its code (0 … 255; an extended key is two entries, 0 then the
// scan code), and the program clock it becomes available at (scripted {WAIT:ms}).
struct Key {
    int code = 0;
    std::uint64_t at_ms = 0;
    friend bool operator==(const Key&, const Key&) = default;
};

// Parses DFBGI_KEYS: plain characters, C escapes (\n \r \t \e \\ \xHH), names in braces
// ({ENTER} {ESC} {SPACE} {TAB} {BACKSPACE} {UP} {DOWN} {LEFT} {RIGHT} {HOME} {END} {PGUP}
// {PGDN} {INS} {DEL} {F1}..{F10}) and {WAIT:ms}. Each key's at_ms is the sum of the waits
// before it. Nothing on an error (message set).
std::optional<std::vector<Key>> parse_keys(std::string_view script, std::string& message);

enum class Button : std::uint8_t { None = 0, Left = 1, Right = 2, Middle = 4 };

struct Click {
    int x = 0;
    int y = 0;
    Button button = Button::Left;
    friend bool operator==(const Click&, const Click&) = default;
};

// Parses DFBGI_MOUSE: "x,y,b;x,y,b…" with b 1 (left), 2 (right), 4 (middle) or 0 (a move).
std::optional<std::vector<Click>> parse_clicks(std::string_view script, std::string& message);

// The DOS code of a WinBGIm mouse event kind (WM_LBUTTONDOWN …), or nothing.
struct MouseEvent {
    int kind = 0; // WM_* number
    int x = 0;
    int y = 0;
};

class InputQueue {
public:
    void push_key(Key key) { keys_.push_back(key); }
    void push_front_key(int code) { keys_.push_front(Key{code, 0}); }
    // The first key if it is available at this clock.
    std::optional<int> pop_key(std::uint64_t now_ms);
    bool key_ready(std::uint64_t now_ms) const {
        return !keys_.empty() && keys_.front().at_ms <= now_ms;
    }
    bool keys_empty() const { return keys_.empty(); }
    // When the first key becomes available (it exists).
    std::uint64_t first_key_at() const { return keys_.front().at_ms; }

    // A click: a button-down event, then a button-up event, at (x, y).
    void push_click(const Click& click);
    void push_mouse_event(const MouseEvent& event);
    bool has_event(int kind) const;
    // The oldest event of this kind, removed.
    std::optional<MouseEvent> pop_event(int kind);
    void clear_events(int kind);
    // The oldest button-down event of any kind, removed (with its button-up).
    std::optional<Click> pop_click();
    bool clicks_empty() const;

    // WinBGIm's setmousequeuestatus: events of a kind that is not queued are left out of the
    // queue (and those already in it are removed), but still reach the handlers.
    void set_queued(int kind, bool queued);
    bool queued(int kind) const;
    // Every event also waits here for the registered mouse handlers, oldest first.
    std::optional<MouseEvent> pop_unhandled();
    bool unhandled_empty() const { return unhandled_.empty(); }
    void clear_unhandled() { unhandled_.clear(); }

private:
    void add_event(const MouseEvent& event);

    std::deque<Key> keys_;
    std::deque<MouseEvent> events_;
    std::deque<MouseEvent> unhandled_;
    unsigned not_queued_ = 0; // bit (kind - WM_MOUSEMOVE)
};

// The handler index of a WinBGIm mouse event kind (WM_MOUSEMOVE … WM_MBUTTONDBLCLK: 0 … 9),
// or -1.
int mouse_kind_index(int kind);

} // namespace df::bgi
