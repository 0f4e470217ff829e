// Uses the installed headers and libraries: a segment drawn into a framebuffer.
#include <df/display_file.hpp>
#include <df/framebuffer.hpp>
#include <df/print.hpp>

#include <cstdio>

int main() {
    df::DisplayFile file;
    file.create_segment(1);
    file.circle({10, 10}, 5);
    file.close_segment();
    df::Framebuffer frame(20, 20);
    std::fputs(df::format_segment_table(file).c_str(), stdout);
    return file.segment(1)->size == 1 && frame.width() == 20 ? 0 : 1;
}
