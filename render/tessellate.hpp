// Turns strokes, discs and polygons (in pixels) into triangles, so the GL side only ever fills
// opaque triangles. Pure functions; they append x,y float pairs (3 vertices per triangle).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "render/draw_list.hpp"

namespace swarmbox::render {

/// Segments a circle of this radius (px) needs to look round.
int circle_segments(double radius_px);

/// A stroke of `width` px along `points`; segments are quads, sharp turns get round joins.
/// `dash` lengths are px along the line, the pattern continuing across vertices.
void stroke_polyline(std::span<const Point> points, bool closed, double width,
                     const std::optional<Dash>& dash, std::vector<float>& out);

void fill_disc(Point centre, double radius, std::vector<float>& out);

/// A circle's outline of `width` px centred on `radius`: an annulus, two triangles a segment.
void stroke_ring(Point centre, double radius, double width, std::vector<float>& out);

/// A simple polygon (either orientation, convex or not) by ear clipping.
void fill_polygon(std::span<const Point> vertices, std::vector<float>& out);

/// Points of a circle's outline, counter-clockwise, not repeating the first.
std::vector<Point> circle_points(Point centre, double radius);

}  // namespace swarmbox::render
