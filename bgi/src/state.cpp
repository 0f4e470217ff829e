// The BGI state: recording into the display file, drawing the new instructions onto the active
// page (render_range), raster operations, named-segment redraws, presenting (window or
// headless PNG files), the program clock and the caps.
#include "state.hpp"

#include "raster/text.hpp"

#include <df/png.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

namespace df::bgi {

namespace {

// Segment 0 is emptied (its pixels stay on the page) when it holds this many instructions and
// no named segment exists, so that a program drawing forever stays within bounded memory.
constexpr std::size_t drop_threshold = std::size_t{1} << 18;
constexpr std::uint64_t refresh_ns = 25'000'000; // the steady refresh, 40 Hz
constexpr std::uint64_t default_max_frames = 10'000;
constexpr std::uint64_t default_max_ms = 600'000;

std::uint64_t steady_ns() {
    return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                          std::chrono::steady_clock::now().time_since_epoch())
                                          .count());
}

Logical rgb_logical(std::uint32_t rgb) {
    std::uint32_t value = rgb & 0x00FFFFFFu;
    if (value < 16) {
        value |= 0x00010000u; // (0, 0, b < 16) would read as an index
    }
    return 0xFF000000u | value;
}

constexpr std::array<signed char, 16> default_palette{0,  1,  2,  3,  4,  5,  20, 7,
                                                      56, 57, 58, 59, 60, 61, 62, 63};

std::uint64_t parse_count(const char* name, std::uint64_t fallback) {
    const char* text = std::getenv(name);
    if (text == nullptr || *text == '\0') {
        return fallback;
    }
    char* end = nullptr;
    const unsigned long long value = std::strtoull(text, &end, 10);
    if (end == text || *end != '\0' || text[0] == '-') {
        std::fprintf(stderr, "dfbgi: %s=%s is not a count\n", name, text);
        std::exit(2);
    }
    return value;
}

std::string environment(const char* name) {
    const char* text = std::getenv(name);
    return text == nullptr ? std::string() : std::string(text);
}

bool environment_headless() {
    const std::string value = environment("DFBGI_HEADLESS");
    return !value.empty() && value != "0";
}

void write_output_at_exit() {
    state().write_output();
}

} // namespace

// ---- colours ----------------------------------------------------------------------------------

Logical logical_color(int bgi_color) {
    const auto bits = static_cast<std::uint32_t>(bgi_color);
    if ((bits & rgb_flag) == rgb_flag) {
        const std::uint32_t r = bits & 0xFFu;
        const std::uint32_t g = (bits >> 8) & 0xFFu;
        const std::uint32_t b = (bits >> 16) & 0xFFu;
        return rgb_logical((r << 16) | (g << 8) | b);
    }
    return logical_index_base | (bits & 15u);
}

int bgi_color_of(Logical logical) {
    if (is_index(logical)) {
        return static_cast<int>(logical & 15u);
    }
    const std::uint32_t r = (logical >> 16) & 0xFFu;
    const std::uint32_t g = (logical >> 8) & 0xFFu;
    const std::uint32_t b = logical & 0xFFu;
    return static_cast<int>(rgb_flag | (b << 16) | (g << 8) | r);
}

std::uint32_t ega_rgb(int ega) {
    const auto bit = [ega](int n) {
        return static_cast<std::uint32_t>((ega >> n) & 1);
    };
    const std::uint32_t r = bit(2) * 0xAA + bit(5) * 0x55;
    const std::uint32_t g = bit(1) * 0xAA + bit(4) * 0x55;
    const std::uint32_t b = bit(0) * 0xAA + bit(3) * 0x55;
    return 0xFF000000u | (r << 16) | (g << 8) | b;
}

Logical combine(Logical destination, Logical source, PutOp op,
                const std::array<std::uint32_t, 16>& display) {
    if (op == PutOp::Copy) {
        return source;
    }
    if (op == PutOp::Not) {
        return is_index(source) ? logical_index_base | (~source & 15u) : rgb_logical(~source);
    }
    if (is_index(destination) && is_index(source)) {
        const std::uint32_t d = destination & 15u;
        const std::uint32_t s = source & 15u;
        const std::uint32_t v = op == PutOp::Xor ? d ^ s : op == PutOp::Or ? d | s : d & s;
        return logical_index_base | v;
    }
    const auto rgb = [&](Logical v) {
        return is_index(v) ? display[v & 15u] : v;
    };
    const std::uint32_t d = rgb(destination);
    const std::uint32_t s = rgb(source);
    return rgb_logical(op == PutOp::Xor ? d ^ s : op == PutOp::Or ? d | s : d & s);
}

// ---- settings ---------------------------------------------------------------------------------

Settings settings_from_environment() {
    Settings s;
    s.headless = environment_headless();
    s.output = environment("DFBGI_OUTPUT");
    s.frames = environment("DFBGI_FRAMES");
    s.max_frames = parse_count("DFBGI_MAX_FRAMES", s.headless ? default_max_frames : 0);
    s.max_ms = parse_count("DFBGI_MAX_MS", s.headless ? default_max_ms : 0);
    return s;
}

std::string frame_path(const std::string& pattern, std::uint64_t n) {
    // The first %d or %0Nd is the frame number; without one, -NNNN goes before the extension.
    const std::size_t percent = pattern.find('%');
    if (percent != std::string::npos) {
        std::size_t i = percent + 1;
        int width = 0;
        while (i < pattern.size() && pattern[i] >= '0' && pattern[i] <= '9' && width < 100) {
            width = width * 10 + (pattern[i] - '0');
            ++i;
        }
        if (i < pattern.size() && pattern[i] == 'd') {
            std::string number = std::to_string(n);
            if (number.size() < static_cast<std::size_t>(width)) {
                number.insert(0, static_cast<std::size_t>(width) - number.size(), '0');
            }
            return pattern.substr(0, percent) + number + pattern.substr(i + 1);
        }
    }
    std::string number = std::to_string(n);
    number.insert(0, number.size() < 4 ? 4 - number.size() : 0, '0');
    const std::size_t dot = pattern.rfind('.');
    if (dot == std::string::npos || pattern.find('/', dot) != std::string::npos) {
        return pattern + "-" + number + ".png";
    }
    return pattern.substr(0, dot) + "-" + number + pattern.substr(dot);
}

// ---- lifecycle --------------------------------------------------------------------------------

State& state() {
    static State* const instance = new State();
    return *instance;
}

bool require_open() {
    if (!state().is_open()) {
        state().result = -1; // grNoInitGraph
        return false;
    }
    return true;
}

bool State::headless() const {
    return settings_read_ ? settings_.headless : environment_headless();
}

void State::read_settings() {
    if (settings_read_) {
        return;
    }
    settings_ = settings_from_environment();
    settings_read_ = true;
    std::string message;
    const auto keys = parse_keys(environment("DFBGI_KEYS"), message);
    if (!keys) {
        std::fprintf(stderr, "dfbgi: %s\n", message.c_str());
        std::exit(2);
    }
    for (const Key& key : *keys) {
        input.push_key(key);
    }
    const auto clicks = parse_clicks(environment("DFBGI_MOUSE"), message);
    if (!clicks) {
        std::fprintf(stderr, "dfbgi: %s\n", message.c_str());
        std::exit(2);
    }
    for (const Click& click : *clicks) {
        input.push_click(click);
    }
    std::atexit(write_output_at_exit);
}

void State::open(int new_driver, int new_mode, int new_width, int new_height,
                 const std::string& title, int left, int top) {
    if (start_ns_ == 0) {
        start_ns_ = steady_ns();
    }
    read_settings();
    if (open_) {
        close();
    }
    driver = new_driver;
    mode = new_mode;
    width = std::clamp(new_width, 1, 8192);
    height = std::clamp(new_height, 1, 8192);
    for (auto& p : pages_) {
        p.resize(width, height, Color{logical_index_base});
        p.clear(Color{logical_index_base});
    }
    base_ = {};
    scratch_.resize(width, height, Color{0});
    scratch_.clear(Color{0});
    file = DisplayFile{};
    receiving_ = unnamed_segment;
    drawn_ = 0;
    playback_ = {};
    active_page = 0;
    visual_page = 0;
    palette = default_palette;
    for (int i = 0; i < 64; ++i) {
        dac[static_cast<std::size_t>(i)] = ega_rgb(i);
    }
    background_rgb.reset();
    refreshing = true;
    defaults();
    if (!settings_.headless) {
        std::string why;
        window_ = open_window(width, height, title, left, top, why);
        if (!window_) {
            std::fprintf(stderr,
                         "dfbgi: cannot open a graphics window: %s. To run without a window, "
                         "set DFBGI_HEADLESS=1 (and DFBGI_OUTPUT=final.png to keep the last "
                         "frame).\n",
                         why.c_str());
            std::exit(3);
        }
    }
    open_ = true;
    output_written_ = false;
    result = 0;
    changed();
    last_present_ns_ = steady_ns();
}

void State::close() {
    if (!open_) {
        return;
    }
    present();
    write_output();
    window_.reset();
    open_ = false;
}

void State::defaults() {
    color = 15;
    background = 0;
    line_style = 0;
    line_pattern = 0xFFFF;
    thickness = 1;
    fill_style = 1;
    fill_color = 15;
    fill_pattern.fill(0xFF);
    font = 0;
    direction = 0;
    char_size = 1;
    user_mult_x = user_div_x = user_mult_y = user_div_y = 1;
    justify_horizontal = 0;
    justify_vertical = 2;
    write_mode = 0;
    aspect_x = aspect_y = 10000;
    viewport = Viewport{0, 0, width - 1, height - 1, true};
    cp_x = cp_y = 0;
    arc = {};
    if (open_) {
        palette = default_palette;
        background_rgb.reset();
        changed();
    }
}

// ---- geometry ---------------------------------------------------------------------------------

View State::screen_view() const {
    View v;
    v.width = width;
    v.height = height;
    v.background = Color{logical_index_base};
    v.window = Box{0.0, static_cast<double>(height), static_cast<double>(width), 0.0};
    v.viewport = v.frame_box();
    v.clipping = Clipping::On;
    return v;
}

View State::view() const {
    View v = screen_view();
    if (viewport.clip) {
        const double l = viewport.left, t = viewport.top;
        const double r = viewport.right + 1.0, b = viewport.bottom + 1.0;
        v.window = Box{l, b, r, t};
        v.viewport = Box{l, height - b, r, height - t};
    }
    return v;
}

int State::text_scale() const {
    if (char_size == 0 && font != 0) {
        // setusercharsize: the vertical factor of the stroked font's size 4, on our 8x8 font.
        const int scale = user_div_y > 0 ? (user_mult_y + user_div_y / 2) / user_div_y : 1;
        return std::clamp(scale, 1, 64);
    }
    return std::clamp(char_size, 1, 64);
}

int State::text_width(const char* text) const {
    const std::size_t cells = raster::text_cell_count(text == nullptr ? "" : text);
    return static_cast<int>(std::min<std::size_t>(cells, 1u << 20)) * 8 * text_scale();
}

int State::text_height(const char*) const {
    return 8 * text_scale();
}

// ---- recording --------------------------------------------------------------------------------

namespace {

LineStyle line_style_of(int style) {
    switch (style) {
    case 1:
        return LineStyle::Dotted;
    case 2:
        return LineStyle::Center;
    case 3:
        return LineStyle::Dashed;
    case 4:
        return LineStyle::Pattern;
    default:
        return LineStyle::Solid;
    }
}

} // namespace

void State::apply_attributes(DisplayFile& target, Attributes attributes) const {
    target.set_color(Color{logical_color(color)});
    if (attributes == Attributes::Color) {
        return;
    }
    if (attributes == Attributes::Text) {
        target.set_text_size(static_cast<std::uint32_t>(text_scale()));
        target.set_text_direction(direction == 1 ? TextDirection::Vertical
                                                 : TextDirection::Horizontal);
        return;
    }
    target.set_line_style(line_style_of(line_style), static_cast<std::uint16_t>(line_pattern));
    target.set_line_width(thickness >= 3 ? 3u : 1u);
    if (attributes == Attributes::Fill) {
        const Color fill{logical_color(fill_color)};
        if (fill_style == 0) {
            target.set_fill(FillStyle::Empty, fill);
        } else if (fill_style >= 2 && fill_style <= 11) {
            target.set_fill(static_cast<FillStyle>(fill_style + 1), fill);
        } else if (fill_style == 12) {
            std::uint64_t bits = 0;
            for (unsigned char row : fill_pattern) {
                bits = (bits << 8) | row;
            }
            target.set_fill(FillStyle::Pattern, fill, bits);
        } else {
            // SOLID_FILL as a pattern of all ones: the same pixels, and the interpreter then
            // outlines the shape in the drawing colour as BGI does (it does not outline solid
            // fills).
            target.set_fill(FillStyle::Pattern, fill, ~std::uint64_t{0});
        }
    }
}

void State::record(Attributes attributes, const std::function<void(DisplayFile&)>& primitive) {
    if (!require_open()) {
        return;
    }
    try {
        apply_attributes(file, attributes);
        primitive(file);
    } catch (const df::Error&) {
        result = -11; // grError
    }
    changed();
    after_draw();
}

void State::record_pixel(int x, int y, int bgi_color) {
    if (!require_open()) {
        return;
    }
    file.set_color(Color{logical_color(bgi_color)});
    file.point(world(x, y));
    changed();
    after_draw();
}

void State::record_with_write_mode(int x0, int y0, int x1, int y1,
                                   const std::function<void(DisplayFile&)>& primitive) {
    if (write_mode == 0) {
        record(Attributes::Line, primitive);
        return;
    }
    if (!require_open()) {
        return;
    }
    raster_begin();
    // Drawn alone into a scratch layer (transparent 0 everywhere outside what it touches), then
    // XORed into the page.
    const int pad = thickness + 2;
    const int left = std::max(0, std::min(x0, x1) - pad);
    const int right = std::min(width - 1, std::max(x0, x1) + pad);
    const int top = std::max(0, std::min(y0, y1) - pad);
    const int bottom = std::min(height - 1, std::max(y0, y1) + pad);
    if (left <= right && top <= bottom) {
        try {
            scratch_file_.new_frame();
            apply_attributes(scratch_file_, Attributes::Line);
            primitive(scratch_file_);
            PlaybackState s;
            render_range(scratch_file_, view(), unnamed_segment, 0, scratch_file_.free_index(), s,
                         scratch_.view());
        } catch (const df::Error&) {
            result = -11;
        }
        const auto colors = display_colors();
        Framebuffer& p = page();
        for (int y = top; y <= bottom; ++y) {
            std::uint32_t* src = scratch_.data() + static_cast<std::size_t>(y) * scratch_.stride();
            std::uint32_t* dst = p.data() + static_cast<std::size_t>(y) * p.stride();
            for (int x = left; x <= right; ++x) {
                if (src[x] != 0) {
                    dst[x] = combine(dst[x], src[x], PutOp::Xor, colors);
                    src[x] = 0;
                }
            }
        }
    }
    raster_end();
    after_draw();
}

// ---- pages ------------------------------------------------------------------------------------

bool State::has_named_segments() const {
    const auto rows = file.segments();
    return std::any_of(rows.begin(), rows.end(),
                       [](const Segment& row) { return row.name != unnamed_segment; });
}

void State::flush() {
    if (!open_) {
        return;
    }
    const auto row = file.segment(receiving_);
    const std::size_t size = row ? row->size : 0;
    if (size < drawn_) {
        drawn_ = 0;
        playback_ = {};
    }
    if (size > drawn_) {
        const bool visible = row->attributes.visibility == Visibility::Visible;
        render_range(file, view(), receiving_, drawn_, size, playback_,
                     visible ? page().view() : PixelView{});
        drawn_ = size;
    }
    if (receiving_ == unnamed_segment && drawn_ > drop_threshold && !has_named_segments()) {
        file.new_frame();
        drawn_ = 0;
        playback_ = {};
    }
}

Logical State::pixel(int x, int y) {
    flush();
    if (!open_ || x < 0 || y < 0 || x >= width || y >= height) {
        return logical_index_base;
    }
    return page().at(x, y);
}

void State::raster_end() {
    changed();
}

void State::clear_device() {
    if (!require_open()) {
        return;
    }
    flush();
    // Segment 0 is emptied (also while a named segment is open: that one stays).
    file.new_frame();
    if (receiving_ == unnamed_segment) {
        drawn_ = 0;
        playback_ = {};
    }
    base_[static_cast<std::size_t>(active_page)].reset();
    cp_x = cp_y = 0;
    redraw();
}

void State::clear_viewport() {
    if (!require_open()) {
        return;
    }
    if (viewport.left == 0 && viewport.top == 0 && viewport.right == width - 1 &&
        viewport.bottom == height - 1) {
        clear_device();
        return;
    }
    if (records_raster()) {
        // A solid bar (not outlined) of the background over the viewport.
        const Point a{static_cast<double>(viewport.left), static_cast<double>(viewport.top)};
        const Point b{viewport.right + 1.0, viewport.bottom + 1.0};
        try {
            file.set_fill(FillStyle::Solid, Color{logical_index_base});
            file.bar(a, b);
        } catch (const df::Error&) {
            result = -11;
        }
        cp_x = cp_y = 0;
        changed();
        return;
    }
    raster_begin();
    Framebuffer& p = page();
    for (int y = std::max(0, viewport.top); y <= std::min(height - 1, viewport.bottom); ++y) {
        std::uint32_t* row = p.data() + static_cast<std::size_t>(y) * p.stride();
        for (int x = std::max(0, viewport.left); x <= std::min(width - 1, viewport.right); ++x) {
            row[x] = logical_index_base;
        }
    }
    cp_x = cp_y = 0;
    raster_end();
}

void State::set_active_page(int p) {
    flush();
    active_page = p;
}

void State::set_visual_page(int p) {
    visual_page = p;
    changed();
}

void State::set_viewport(const Viewport& v) {
    flush();
    viewport = v;
    cp_x = cp_y = 0;
}

void State::redraw() {
    Framebuffer& p = page();
    if (const auto& base = base_[static_cast<std::size_t>(active_page)]) {
        p = *base;
    } else {
        p.clear(Color{logical_index_base});
    }
    std::vector<const Segment*> order;
    for (const Segment& row : file.segments()) {
        if (row.attributes.visibility == Visibility::Visible && row.size > 0) {
            order.push_back(&row);
        }
    }
    std::stable_sort(order.begin(), order.end(), [](const Segment* a, const Segment* b) {
        return a->attributes.priority < b->attributes.priority;
    });
    const View v = screen_view();
    bool receiving_walked = false;
    for (const Segment* row : order) {
        PlaybackState s;
        render_range(file, v, row->name, 0, row->size, s, p.view());
        if (row->name == receiving_) {
            playback_ = s;
            receiving_walked = true;
        }
    }
    const auto receiving = file.segment(receiving_);
    drawn_ = receiving ? receiving->size : 0;
    if (!receiving_walked) {
        playback_ = {};
        render_range(file, v, receiving_, 0, drawn_, playback_, PixelView{});
    }
    changed();
}

int State::segment_call(const std::function<void(DisplayFile&)>& operation, Redraw redraws) {
    if (!require_open()) {
        return -1 - static_cast<int>(ErrorCode::InvalidArgument);
    }
    flush();
    try {
        operation(file);
    } catch (const df::Error& error) {
        result = -11;
        return -1 - static_cast<int>(error.code());
    }
    const SegmentName now_receiving = file.open_segment().value_or(unnamed_segment);
    if (now_receiving != receiving_) {
        receiving_ = now_receiving;
        const auto row = file.segment(receiving_);
        drawn_ = row ? row->size : 0;
        playback_ = {};
    }
    if (redraws == Redraw::Yes) {
        redraw();
    }
    return 0;
}

int State::create_segment(SegmentName name) {
    if (!require_open()) {
        return -1 - static_cast<int>(ErrorCode::InvalidArgument);
    }
    flush();
    if (!has_named_segments() && !file.open_segment() && is_valid_name(name) &&
        !file.contains(name)) {
        // What segment 0 drew becomes the background the named segments are redrawn on.
        for (std::size_t i = 0; i < pages_.size(); ++i) {
            base_[i] = pages_[i];
        }
        file.new_frame();
        drawn_ = 0;
        playback_ = {};
    }
    return segment_call([name](DisplayFile& f) { f.create_segment(name); }, Redraw::No);
}

// ---- presenting, time, input ------------------------------------------------------------------

std::array<std::uint32_t, 16> State::display_colors() const {
    std::array<std::uint32_t, 16> colors{};
    for (std::size_t i = 0; i < 16; ++i) {
        colors[i] = dac[static_cast<std::size_t>(palette[i] & 63)];
    }
    if (background_rgb) {
        colors[0] = *background_rgb;
    }
    return colors;
}

void State::display(const Framebuffer& logical, Framebuffer& out) const {
    if (out.width() != logical.width() || out.height() != logical.height()) {
        out.resize(logical.width(), logical.height());
    }
    const auto colors = display_colors();
    const std::size_t count =
        static_cast<std::size_t>(logical.width()) * static_cast<std::size_t>(logical.height());
    const std::uint32_t* src = logical.data();
    std::uint32_t* dst = out.data();
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint32_t v = src[i];
        dst[i] = (v & 0x00FFFFF0u) == 0 ? colors[v & 15u] : v;
    }
}

void State::present() {
    if (!open_) {
        return;
    }
    flush();
    pump();
    const bool changed_since = changes_ != presented_changes_;
    if (!changed_since && !window_) {
        return;
    }
    display(pages_[static_cast<std::size_t>(visual_page)], shown_);
    if (window_) {
        window_->show(shown_);
    }
    last_present_ns_ = steady_ns();
    if (!changed_since) {
        return;
    }
    presented_changes_ = changes_;
    if (!settings_.frames.empty()) {
        try {
            write_png(frame_path(settings_.frames, frames_), shown_);
        } catch (const std::exception& error) {
            std::fprintf(stderr, "dfbgi: DFBGI_FRAMES: %s\n", error.what());
        }
    }
    ++frames_;
    if (settings_.max_frames != 0 && frames_ >= settings_.max_frames) {
        end_run(0, "dfbgi: the frame cap is reached (" + std::to_string(settings_.max_frames) +
                       " frames, DFBGI_MAX_FRAMES); the run ends with this frame");
    }
}

void State::present_if_due() {
    if (!open_ || !window_) {
        if (open_ && receiving_ == unnamed_segment) {
            const auto row = file.segment(receiving_);
            if (row && row->size > drop_threshold) {
                flush();
            }
        }
        return;
    }
    if (steady_ns() - last_present_ns_ >= refresh_ns) {
        if (refreshing) {
            present();
        } else {
            pump(); // the events still arrive (and reach the handlers)
            last_present_ns_ = steady_ns();
        }
    }
}

std::uint64_t State::now_ms() {
    if (headless()) {
        return virtual_ms_;
    }
    if (start_ns_ == 0) {
        start_ns_ = steady_ns();
    }
    return (steady_ns() - start_ns_) / 1'000'000;
}

void State::advance_ms(std::uint64_t ms) {
    if (headless()) {
        read_settings();
        virtual_ms_ += ms;
        if (settings_.max_ms != 0 && virtual_ms_ >= settings_.max_ms) {
            end_run(0, "dfbgi: the time cap is reached (" + std::to_string(settings_.max_ms) +
                           " ms of program clock, DFBGI_MAX_MS); the run ends with this frame");
        }
        return;
    }
    const std::uint64_t until = now_ms() + ms;
    while (true) {
        const std::uint64_t now = now_ms();
        if (now >= until) {
            break;
        }
        const auto slice = static_cast<unsigned>(std::min<std::uint64_t>(until - now, 10));
        if (window_) {
            window_->wait(slice);
            pump();
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(slice));
        }
    }
    if (settings_.max_ms != 0 && now_ms() >= settings_.max_ms) {
        end_run(0, "dfbgi: the time cap is reached (DFBGI_MAX_MS); the run ends");
    }
}

void State::pump() {
    if (window_ && !window_->poll(input, pointer)) {
        end_run(0, ""); // the window was closed: WinBGIm ends the program
    }
    call_mouse_handlers();
}

void State::call_mouse_handlers() {
    if (calling_handlers_ || input.unhandled_empty()) {
        return;
    }
    const bool any = std::any_of(mouse_handlers.begin(), mouse_handlers.end(),
                                 [](MouseHandler h) { return h != nullptr; });
    if (!any) {
        // A window's event finds no handler and is gone; a script's clicks wait for one.
        if (!headless()) {
            input.clear_unhandled();
        }
        return;
    }
    calling_handlers_ = true; // a handler that calls delay or getch must not re-enter
    while (const auto event = input.pop_unhandled()) {
        const int index = mouse_kind_index(event->kind);
        pointer.x = event->x;
        pointer.y = event->y;
        if (index >= 0 && mouse_handlers[static_cast<std::size_t>(index)] != nullptr) {
            mouse_handlers[static_cast<std::size_t>(index)](event->x, event->y);
        }
        // A headless run hands over one scripted click (button-down and button-up) a call, so
        // that the program's loop runs between clicks as it would between a user's.
        const bool button_down =
            event->kind == 0x0201 || event->kind == 0x0204 || event->kind == 0x0207;
        if (headless() && !button_down) {
            break;
        }
    }
    calling_handlers_ = false;
}

void State::delay(unsigned ms) {
    present_automatically();
    advance_ms(ms);
}

int State::kbhit() {
    pump();
    if (headless()) {
        present_automatically();
    } else {
        present_if_due();
    }
    if (input.key_ready(now_ms())) {
        return 1;
    }
    if (headless()) {
        advance_ms(poll_ms);
    }
    return input.key_ready(now_ms()) ? 1 : 0;
}

int State::getch() {
    present_automatically();
    while (true) {
        pump();
        if (const auto key = input.pop_key(now_ms())) {
            return *key;
        }
        if (headless()) {
            if (input.keys_empty()) {
                end_run(0, "dfbgi: getch waits for a key and no scripted key is left "
                           "(DFBGI_KEYS); the run ends with this frame");
            }
            const std::uint64_t at = input.first_key_at();
            advance_ms(at > virtual_ms_ ? at - virtual_ms_ : 0);
        } else if (window_) {
            window_->wait(10);
            if (settings_.max_ms != 0 && now_ms() >= settings_.max_ms) {
                end_run(0, "dfbgi: the time cap is reached (DFBGI_MAX_MS); the run ends");
            }
        } else {
            return -1; // no window and not headless: the terminal (handled by the caller)
        }
    }
}

void State::end_run(int status, const std::string& notice) {
    if (!notice.empty()) {
        std::fprintf(stderr, "%s\n", notice.c_str());
    }
    if (open_) {
        write_output();
        open_ = false;
    }
    window_.reset();
    std::exit(status);
}

Framebuffer State::displayed_page(int p) {
    flush();
    Framebuffer out;
    display(pages_[static_cast<std::size_t>(p == 1 ? 1 : 0)], out);
    return out;
}

void State::write_output() {
    if (!open_ || settings_.output.empty()) {
        return;
    }
    flush();
    display(pages_[static_cast<std::size_t>(visual_page)], shown_);
    try {
        write_png(settings_.output, shown_);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "dfbgi: DFBGI_OUTPUT: %s\n", error.what());
    }
    output_written_ = true;
}

PointerState State::mouse_state() {
    if (!headless()) {
        pump();
        return pointer;
    }
    if (mouse_pressed_shown_) {
        mouse_pressed_shown_ = false;
        pointer.buttons = 0;
        return pointer;
    }
    if (const auto click = input.pop_click()) {
        pointer = {click->x, click->y, static_cast<int>(click->button)};
        mouse_pressed_shown_ = true;
        return pointer;
    }
    pointer.buttons = 0;
    return pointer;
}

} // namespace df::bgi
