// What a tile draws and where: every placement turned into element drawings, including the
// wrapped copies (offsets of whole tile widths and heights) of those that cross the border,
// so that the tile repeats seamlessly (straight repeat). Shared by every output format.
#pragma once
#include <optional>
#include <vector>

#include "print/tile.hpp"

namespace tessera::print {

// One drawing of an element: its box centred on (x, y) and turned by angle (tile mm).
struct Instance {
    int cls = 0;
    double x = 0, y = 0, angle = 0;
    double radius = 0;  // of the circle around the box: what the drawing can touch
};

struct Scene {
    double width = 0, height = 0;  // mm
    std::optional<Rgb> background;
    std::vector<BoxSize> boxes;    // per class
    std::vector<Instance> instances;  // in drawing order: placement order, copies together
};

// Throws std::invalid_argument on a class index out of range or non-finite numbers: the
// job layer validates user input before it gets here.
Scene layout_tile(const TileSpec& spec, const std::vector<TileClass>& classes,
                  const std::vector<Placement>& placements);

// Draws the background and every instance touching the rectangle [x0, x1] x [y0, y1]
// (tile mm) into cr, whose user space must be tile millimetres. renderers are per class.
struct Rect { double x0, y0, x1, y1; };
void draw_scene(cairo_t* cr, const Scene& scene, const std::vector<ElementRenderer>& renderers, Rect visible);

std::vector<ElementRenderer> open_renderers(const std::vector<TileClass>& classes);

}  // namespace tessera::print
