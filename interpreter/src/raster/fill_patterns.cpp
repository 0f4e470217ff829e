// The fill style → Paint mapping; the bitmaps themselves are in fill_patterns.hpp.
#include "raster/fill_patterns.hpp"

namespace df::raster {

std::optional<std::uint64_t> fill_pattern_bits(FillStyle style, std::uint64_t user_pattern) {
    switch (style) {
    case FillStyle::Hollow:
        return std::nullopt;
    case FillStyle::Empty:
        return 0;
    case FillStyle::Solid:
        return ~std::uint64_t{0};
    case FillStyle::Line:
        return bgi_pattern::line;
    case FillStyle::LtSlash:
        return bgi_pattern::lt_slash;
    case FillStyle::Slash:
        return bgi_pattern::slash;
    case FillStyle::BkSlash:
        return bgi_pattern::bk_slash;
    case FillStyle::LtBkSlash:
        return bgi_pattern::lt_bk_slash;
    case FillStyle::Hatch:
        return bgi_pattern::hatch;
    case FillStyle::XHatch:
        return bgi_pattern::x_hatch;
    case FillStyle::Interleave:
        return bgi_pattern::interleave;
    case FillStyle::WideDot:
        return bgi_pattern::wide_dot;
    case FillStyle::CloseDot:
        return bgi_pattern::close_dot;
    case FillStyle::Pattern:
        return user_pattern;
    }
    return std::nullopt;
}

std::optional<Paint> paint_for(FillStyle style, Color fill, Color background,
                               std::uint64_t user_pattern) {
    switch (style) {
    case FillStyle::Hollow:
        return std::nullopt;
    case FillStyle::Empty:
        return Paint::solid(background);
    case FillStyle::Solid:
        return Paint::solid(fill);
    default:
        break;
    }
    const std::optional<std::uint64_t> bits = fill_pattern_bits(style, user_pattern);
    if (!bits) {
        return std::nullopt;
    }
    return Paint::with_pattern(fill, background, *bits);
}

} // namespace df::raster
