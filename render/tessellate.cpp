#include "render/tessellate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarmbox::render {

namespace {

// Below this turn the wedge a join would fill is under a tenth of the line width: skip it.
constexpr double kJoinMinTurnRad = 0.25;

void push(std::vector<float>& out, Point a, Point b, Point c) {
  out.insert(out.end(),
             {static_cast<float>(a.x), static_cast<float>(a.y), static_cast<float>(b.x),
              static_cast<float>(b.y), static_cast<float>(c.x), static_cast<float>(c.y)});
}

void quad(Point a, Point b, double half_width, std::vector<float>& out) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length = std::hypot(dx, dy);
  if (length <= 0) return;
  const double nx = -dy / length * half_width, ny = dx / length * half_width;
  const Point a0{a.x + nx, a.y + ny}, a1{a.x - nx, a.y - ny};
  const Point b0{b.x + nx, b.y + ny}, b1{b.x - nx, b.y - ny};
  push(out, a0, a1, b1);
  push(out, a0, b1, b0);
}

double cross(Point o, Point a, Point b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool inside_triangle(Point p, Point a, Point b, Point c) {
  return cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0;
}

}  // namespace

int circle_segments(double radius_px) {
  return std::clamp(static_cast<int>(std::ceil(2 * std::numbers::pi * radius_px / 3.0)), 8, 256);
}

std::vector<Point> circle_points(Point centre, double radius) {
  const int n = circle_segments(radius);
  std::vector<Point> points;
  points.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * k / n;
    points.push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)});
  }
  return points;
}

void fill_disc(Point centre, double radius, std::vector<float>& out) {
  const std::vector<Point> rim = circle_points(centre, radius);
  for (std::size_t k = 0; k < rim.size(); ++k) push(out, centre, rim[k], rim[(k + 1) % rim.size()]);
}

void stroke_ring(Point centre, double radius, double width, std::vector<float>& out) {
  const double inner = std::max(0.0, radius - 0.5 * width), outer = radius + 0.5 * width;
  const int n = circle_segments(outer);
  for (int k = 0; k < n; ++k) {
    const double a0 = 2 * std::numbers::pi * k / n, a1 = 2 * std::numbers::pi * (k + 1) / n;
    const Point i0{centre.x + inner * std::cos(a0), centre.y + inner * std::sin(a0)};
    const Point i1{centre.x + inner * std::cos(a1), centre.y + inner * std::sin(a1)};
    const Point o0{centre.x + outer * std::cos(a0), centre.y + outer * std::sin(a0)};
    const Point o1{centre.x + outer * std::cos(a1), centre.y + outer * std::sin(a1)};
    push(out, i0, o0, o1);
    push(out, i0, o1, i1);
  }
}

void stroke_polyline(std::span<const Point> points, bool closed, double width,
                     const std::optional<Dash>& dash, std::vector<float>& out) {
  const std::size_t n = points.size();
  if (n < 2 || width <= 0) return;
  const double half = 0.5 * width;
  const std::size_t segments = closed ? n : n - 1;

  if (!dash) {
    for (std::size_t k = 0; k < segments; ++k) quad(points[k], points[(k + 1) % n], half, out);
    // Round joins where the direction turns enough to leave a visible notch.
    for (std::size_t k = closed ? 0 : 1; k < (closed ? n : n - 1); ++k) {
      const Point prev = points[(k + n - 1) % n], here = points[k], next = points[(k + 1) % n];
      const double a1 = std::atan2(here.y - prev.y, here.x - prev.x);
      const double a2 = std::atan2(next.y - here.y, next.x - here.x);
      double turn = std::abs(a2 - a1);
      if (turn > std::numbers::pi) turn = 2 * std::numbers::pi - turn;
      if (turn >= kJoinMinTurnRad && width >= 1.5) fill_disc(here, half, out);
    }
    return;
  }

  // Dashes: walk the line, carrying the pattern's phase across vertices.
  const double on = std::max(0.5, dash->on_px), off = std::max(0.5, dash->off_px);
  bool drawing = true;
  double left_in_phase = on;
  for (std::size_t k = 0; k < segments; ++k) {
    const Point a = points[k], b = points[(k + 1) % n];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    double done = 0.0;
    while (done < length) {
      const double step = std::min(left_in_phase, length - done);
      if (drawing) {
        const double t0 = done / length, t1 = (done + step) / length;
        quad({a.x + (b.x - a.x) * t0, a.y + (b.y - a.y) * t0},
             {a.x + (b.x - a.x) * t1, a.y + (b.y - a.y) * t1}, half, out);
      }
      done += step;
      left_in_phase -= step;
      if (left_in_phase <= 1e-9) {
        drawing = !drawing;
        left_in_phase = drawing ? on : off;
      }
    }
  }
}

void fill_polygon(std::span<const Point> vertices, std::vector<float>& out) {
  std::vector<Point> poly(vertices.begin(), vertices.end());
  if (poly.size() < 3) return;
  double area = 0.0;
  for (std::size_t k = 0; k < poly.size(); ++k)
    area += cross({0, 0}, poly[k], poly[(k + 1) % poly.size()]);
  if (area < 0) std::reverse(poly.begin(), poly.end());  // counter-clockwise from here on

  // Ear clipping: O(n^2), fine for obstacle outlines.
  std::size_t guard = 0;
  while (poly.size() > 3 && guard++ < 4 * vertices.size() * vertices.size()) {
    bool clipped = false;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const std::size_t m = poly.size();
      const Point a = poly[(k + m - 1) % m], b = poly[k], c = poly[(k + 1) % m];
      if (cross(a, b, c) <= 0) continue;  // reflex or degenerate corner
      bool empty = true;
      for (std::size_t j = 0; j < m && empty; ++j) {
        if (j == k || j == (k + m - 1) % m || j == (k + 1) % m) continue;
        empty = !inside_triangle(poly[j], a, b, c);
      }
      if (!empty) continue;
      push(out, a, b, c);
      poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
      break;
    }
    if (!clipped) {  // not simple (self-intersecting): draw what is left as a fan
      for (std::size_t k = 1; k + 1 < poly.size(); ++k) push(out, poly[0], poly[k], poly[k + 1]);
      return;
    }
  }
  if (poly.size() == 3) push(out, poly[0], poly[1], poly[2]);
}

}  // namespace swarmbox::render
