// The lab programs of tests/bgi/programs (one or more per seed exercise), each built with dfbgi
// as it is, run headless with scripted input, and its final frame compared with its golden.
#include "lab_support.hpp"

using df::test::check_lab_program;
using df::test::LabScript;

// LAB_PROGRAM(file) runs with no keys (a getch then ends the run); LAB_PROGRAM_SCRIPTED gives
// the keys (DFBGI_KEYS), the clicks (DFBGI_MOUSE) and a cap on the program clock (0: none).
#define LAB_PROGRAM_SCRIPTED(file, keys, mouse, max_ms)                                            \
    TEST_CASE("Lab program " file " builds, runs headless and ends on its golden frame",           \
              "[lab]") {                                                                           \
        check_lab_program(file, LabScript{keys, mouse, max_ms, 0});                                \
    }
#define LAB_PROGRAM(file) LAB_PROGRAM_SCRIPTED(file, "", "", 0)

// Fill the circle, move up into the star and fill it, move to the square and fill it.
const char* const boundary_fill_keys =
    "{ENTER}{UP}{UP}{UP}{UP}{UP}{UP}{UP}{UP}{UP}{UP}{ENTER}"
    "{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}"
    "{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}{LEFT}"
    "{UP}{UP}{UP}{UP}{UP}{UP}{UP}{ENTER}{ESC}";
// Inside the rectangle, the circle, the triangle and the lower half of the small rectangle.
const char* const flood_fill_clicks = "150,125,1;320,250,1;500,120,1;140,390,1";

LAB_PROGRAM("dda_lines.c")
LAB_PROGRAM("bresenham_lines.c")
LAB_PROGRAM("line_styles.c")
LAB_PROGRAM("midpoint_circle.c")
LAB_PROGRAM("bresenham_circle.c")
LAB_PROGRAM("midpoint_ellipse.c")
LAB_PROGRAM("ellipse_attributes.c")
LAB_PROGRAM_SCRIPTED("flood_fill_mouse.c", "", flood_fill_clicks, 0)
LAB_PROGRAM_SCRIPTED("boundary_fill_keys.c", boundary_fill_keys, "", 0)
LAB_PROGRAM("fill_patterns.c")
LAB_PROGRAM("scanline_fill.c")
LAB_PROGRAM_SCRIPTED("cohen_sutherland.c", "  ", "", 0)
LAB_PROGRAM("window_viewport.c")
LAB_PROGRAM_SCRIPTED("sutherland_hodgman.c", " ", "", 0)
LAB_PROGRAM("scaling.c")
LAB_PROGRAM("rotation.c")
LAB_PROGRAM("reflection.c")
LAB_PROGRAM("shear.c")
LAB_PROGRAM("composite_cout.c")
LAB_PROGRAM("koch_curve.c")
LAB_PROGRAM("bezier_curve.c")
LAB_PROGRAM("hilbert_curve.c")
LAB_PROGRAM("man_in_rain.c")
LAB_PROGRAM("sunrise_sunset.c")
// Runs until a key: the cap on the program clock ends it after 3 s.
LAB_PROGRAM_SCRIPTED("bouncing_ball.c", "", "", 3000)
LAB_PROGRAM("moving_car.c")
// gettime starts at 10:10:00 in headless runs; the key comes at 5 s, so the last second drawn
// is 10:10:04.
LAB_PROGRAM_SCRIPTED("analog_clock.c", "{WAIT:5000}q", "", 0)
LAB_PROGRAM("bar_chart.c")
LAB_PROGRAM("pie_chart.c")
LAB_PROGRAM("pattern_oop.cpp")
LAB_PROGRAM("DOSLEFT.C")
LAB_PROGRAM("own_circle.c")
LAB_PROGRAM("text_styles.c")
LAB_PROGRAM("cube_projection.c")
LAB_PROGRAM("transform_3d.c")
LAB_PROGRAM("fractal_tree.c")
LAB_PROGRAM("image_animation.c")
LAB_PROGRAM("segments_windmill.c")
