// InputMapper: keys, clicks, drags and the wheel become the viewer's actions.
#include <df/viewer/actions.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace df::viewer;
using df::Point;

namespace {

template <class A>
bool is(const std::optional<Action>& action) {
    return action && std::holds_alternative<A>(*action);
}

} // namespace

TEST_CASE("Each control key maps to its action", "[viewer][input]") {
    InputMapper mapper;
    CHECK(is<action::TogglePause>(mapper.map(InputEvent::character_key(' '))));
    CHECK(is<action::StepForward>(mapper.map(InputEvent::key_down(Key::Right))));
    CHECK(is<action::StepBack>(mapper.map(InputEvent::key_down(Key::Left))));
    CHECK(is<action::Restart>(mapper.map(InputEvent::key_down(Key::Home))));
    CHECK(is<action::ToggleTable>(mapper.map(InputEvent::character_key('t'))));
    CHECK(is<action::ToggleStats>(mapper.map(InputEvent::character_key('f'))));
    CHECK(is<action::ToggleHelp>(mapper.map(InputEvent::character_key('?'))));
    CHECK(is<action::ToggleClipping>(mapper.map(InputEvent::character_key('c'))));
    CHECK(is<action::Screenshot>(mapper.map(InputEvent::character_key('s'))));
    CHECK(is<action::ResetView>(mapper.map(InputEvent::character_key('0'))));
    CHECK(is<action::Quit>(mapper.map(InputEvent::character_key('q'))));
    CHECK(is<action::Quit>(mapper.map(InputEvent::key_down(Key::Escape))));
    CHECK(is<action::Quit>(mapper.map(InputEvent::quit())));
    CHECK_FALSE(mapper.map(InputEvent::character_key('x')));
    CHECK_FALSE(mapper.map(InputEvent::key_down(Key::Up)));
}

TEST_CASE("Digit keys 1 to 9 toggle the visibility of segments 1 to 9", "[viewer][input]") {
    InputMapper mapper;
    for (char32_t c = '1'; c <= '9'; ++c) {
        const auto action = mapper.map(InputEvent::character_key(c));
        REQUIRE(is<action::ToggleVisibility>(action));
        CHECK(std::get<action::ToggleVisibility>(*action).segment == static_cast<int>(c - '0'));
    }
}

TEST_CASE("A press and release that stays within the tolerance is a click that picks",
          "[viewer][input]") {
    InputMapper mapper;
    CHECK_FALSE(mapper.map(InputEvent::mouse_down({100.5, 200.5})));
    CHECK_FALSE(mapper.map(InputEvent::mouse_move({102.5, 198.5}, 1)));
    const auto up = mapper.map(InputEvent::mouse_up({102.5, 198.5}));
    REQUIRE(is<action::Pick>(up));
    CHECK(std::get<action::Pick>(*up).at == Point{100.5, 200.5});
}

TEST_CASE("A drag pans by the pointer's movement and does not pick", "[viewer][input]") {
    InputMapper mapper;
    mapper.map(InputEvent::mouse_down({100, 100}));
    const auto first = mapper.map(InputEvent::mouse_move({110, 95}, 1));
    REQUIRE(is<action::Pan>(first));
    CHECK(std::get<action::Pan>(*first).delta == Point{10, -5});
    CHECK(mapper.dragging());
    const auto second = mapper.map(InputEvent::mouse_move({111, 97}, 1));
    REQUIRE(is<action::Pan>(second));
    CHECK(std::get<action::Pan>(*second).delta == Point{1, 2});
    CHECK_FALSE(mapper.map(InputEvent::mouse_up({111, 97})));
    CHECK_FALSE(mapper.dragging());
    // Moves without a press do nothing.
    CHECK_FALSE(mapper.map(InputEvent::mouse_move({150, 150})));
}

TEST_CASE("A cancelled press neither picks nor pans", "[viewer][input]") {
    InputMapper mapper;
    mapper.map(InputEvent::mouse_down({100, 100}));
    mapper.cancel_press();
    CHECK_FALSE(mapper.map(InputEvent::mouse_move({150, 150}, 1)));
    CHECK_FALSE(mapper.map(InputEvent::mouse_up({150, 150})));
}

TEST_CASE("Other buttons neither pick nor pan", "[viewer][input]") {
    InputMapper mapper;
    CHECK_FALSE(mapper.map(InputEvent::mouse_down({10, 10}, MouseButton::Right)));
    CHECK_FALSE(mapper.map(InputEvent::mouse_move({50, 50}, 4)));
    CHECK_FALSE(mapper.map(InputEvent::mouse_up({50, 50}, MouseButton::Right)));
}

TEST_CASE("The wheel zooms about the pointer, 1.25 per notch", "[viewer][input]") {
    InputMapper mapper;
    const auto in = mapper.map(InputEvent::wheel_turn({40, 30}, 1));
    REQUIRE(is<action::Zoom>(in));
    CHECK(std::get<action::Zoom>(*in).at == Point{40, 30});
    CHECK(std::get<action::Zoom>(*in).factor == Approx(1.25));
    const auto out = mapper.map(InputEvent::wheel_turn({40, 30}, -2));
    REQUIRE(is<action::Zoom>(out));
    CHECK(std::get<action::Zoom>(*out).factor == Approx(1.0 / (1.25 * 1.25)));
    CHECK_FALSE(mapper.map(InputEvent::wheel_turn({40, 30}, 0)));
    CHECK_FALSE(mapper.map(InputEvent::wheel_turn({40, 30}, std::nan(""))));
}

TEST_CASE("A resize event carries the new size", "[viewer][input]") {
    InputMapper mapper;
    const auto action = mapper.map(InputEvent::resize(1024, 700));
    REQUIRE(is<action::Resize>(action));
    CHECK(std::get<action::Resize>(*action).width == 1024);
    CHECK(std::get<action::Resize>(*action).height == 700);
}

TEST_CASE("The controls table names every key the mapper knows", "[viewer][input]") {
    std::string keys;
    for (const Control& control : viewer_controls()) {
        keys += std::string(control.keys) + "|";
    }
    for (const char* key : {"space", "right", "left", "Home", "t", "f", "?", "1 ... 9", "click",
                            "wheel", "drag", "0", "c", "s", "q", "Esc"}) {
        CAPTURE(key);
        CHECK(keys.find(std::string(key) + "|") != std::string::npos);
    }
}
