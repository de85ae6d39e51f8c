#include "steady/sim/contact_screen.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

namespace steady::sim {
namespace {

// |p − closest point of the box (centre c, rotation R row-major, half sizes s) to p|.
double point_box_distance(const mjtNum* p, const mjtNum* c, const mjtNum* R, const mjtNum* s) {
  mjtNum d[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    // The box's axis i is column i of R.
    const double local = d[0] * R[i] + d[1] * R[3 + i] + d[2] * R[6 + i];
    const double out = std::max(std::abs(local) - s[i], 0.0);
    sum += out * out;
  }
  return std::sqrt(sum);
}

double centre_distance(const mjtNum* a, const mjtNum* b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace

ContactScreen::ContactScreen(const mjModel* model) : model_(model) {
  const mjModel* m = model;
  for (int a = 0; a < m->ngeom; ++a) {
    for (int b = a + 1; b < m->ngeom; ++b) {
      const bool compatible = (m->geom_contype[a] & m->geom_conaffinity[b]) != 0 ||
                              (m->geom_contype[b] & m->geom_conaffinity[a]) != 0;
      const int body_a = m->geom_bodyid[a], body_b = m->geom_bodyid[b];
      // MuJoCo never collides geoms of one body or of two bodies welded together (both
      // fixed to the world, for instance).
      if (!compatible || body_a == body_b || m->body_weldid[body_a] == m->body_weldid[body_b]) {
        continue;
      }
      pairs_.push_back({a, b, m->geom_margin[a] + m->geom_margin[b] + kSafety});
      geoms_.push_back(a);
      geoms_.push_back(b);
    }
  }
  std::sort(geoms_.begin(), geoms_.end());
  geoms_.erase(std::unique(geoms_.begin(), geoms_.end()), geoms_.end());
  keep_.assign(static_cast<std::size_t>(m->ngeom), 0);
  // Offsets along the tree (a sum over all bodies bounds any one path), then the farthest
  // point of a moving geom from its body's frame.
  const mjtNum zero[3] = {0.0, 0.0, 0.0};
  for (int b = 1; b < m->nbody; ++b) travel_reach_ += centre_distance(m->body_pos + 3 * b, zero);
  for (int j = 0; j < m->njnt; ++j) travel_reach_ += centre_distance(m->jnt_pos + 3 * j, zero);
  double geom_extent = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->body_weldid[m->geom_bodyid[g]] == 0) continue;  // fixed to the world
    geom_extent =
        std::max(geom_extent, centre_distance(m->geom_pos + 3 * g, zero) + m->geom_rbound[g]);
  }
  travel_reach_ += geom_extent;
}

double ContactScreen::distance_bound(const mjData* data, int a, int b) const noexcept {
  const mjModel* m = model_;
  const int type_a = m->geom_type[a], type_b = m->geom_type[b];
  const mjtNum* c_a = data->geom_xpos + 3 * a;
  const mjtNum* c_b = data->geom_xpos + 3 * b;
  if (type_b == mjGEOM_PLANE || (type_b == mjGEOM_BOX && type_a != mjGEOM_PLANE)) {
    std::swap(a, b);
    std::swap(c_a, c_b);
  }
  // a is now the plane or the box, if either is one.
  const mjtNum* R_a = data->geom_xmat + 9 * a;
  const double r_b = m->geom_rbound[b];
  switch (m->geom_type[a]) {
    case mjGEOM_PLANE:
      if (m->geom_type[b] == mjGEOM_PLANE) return 0.0;  // never screened
      // The plane's normal is its z axis, column 2 of R.
      return (c_b[0] - c_a[0]) * R_a[2] + (c_b[1] - c_a[1]) * R_a[5] + (c_b[2] - c_a[2]) * R_a[8] -
             r_b;
    case mjGEOM_BOX:
      return point_box_distance(c_b, c_a, R_a, m->geom_size + 3 * a) - r_b;
    default:
      return centre_distance(c_a, c_b) - m->geom_rbound[a] - r_b;
  }
}

std::size_t ContactScreen::screen(const mjData* data, mjModel* target) noexcept {
  for (int g : geoms_) keep_[static_cast<std::size_t>(g)] = 0;
  for (const Pair& p : pairs_) {
    const auto a = static_cast<std::size_t>(p.a), b = static_cast<std::size_t>(p.b);
    if (keep_[a] && keep_[b]) continue;
    if (distance_bound(data, p.a, p.b) <= p.reach) {
      keep_[a] = 1;
      keep_[b] = 1;
    }
  }
  std::size_t kept = 0;
  for (int g : geoms_) {
    const bool keep = keep_[static_cast<std::size_t>(g)] != 0;
    target->geom_contype[g] = keep ? model_->geom_contype[g] : 0;
    target->geom_conaffinity[g] = keep ? model_->geom_conaffinity[g] : 0;
    kept += keep ? 1 : 0;
  }
  return kept;
}

}  // namespace steady::sim
