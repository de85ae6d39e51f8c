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
  // The predefined pairs: usable for the pair mode when the model collides dynamically (its
  // own steps ignore them) and each is one of the pairs above.
  predefined_.assign(pairs_.size(), -1);
  pair_mode_possible_ = m->opt.collision == mjCOL_DYNAMIC && m->npair > 0;
  for (int p = 0; p < m->npair; ++p) {
    const int g1 = m->pair_geom1[p], g2 = m->pair_geom2[p];
    bool found = false;
    for (std::size_t i = 0; i < pairs_.size(); ++i) {
      if ((pairs_[i].a == g1 && pairs_[i].b == g2) || (pairs_[i].a == g2 && pairs_[i].b == g1)) {
        predefined_[i] = p;
        found = true;
      }
    }
    if (!found) pair_mode_possible_ = false;
  }
  std::sort(geoms_.begin(), geoms_.end());
  geoms_.erase(std::unique(geoms_.begin(), geoms_.end()), geoms_.end());
  keep_.assign(static_cast<std::size_t>(m->ngeom), 0);
  // The bodies that own a collidable geom (the world, with the table, among them).
  for (int g : geoms_) bodies_.push_back(m->geom_bodyid[g]);
  std::sort(bodies_.begin(), bodies_.end());
  bodies_.erase(std::unique(bodies_.begin(), bodies_.end()), bodies_.end());
  body_kept_.assign(static_cast<std::size_t>(m->nbody), 0);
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

void ContactScreen::prepare(mjModel* target) const noexcept {
  if (!pair_mode_possible_) return;
  const mjModel* m = model_;
  for (int p = 0; p < m->npair; ++p) {
    const int g1 = m->pair_geom1[p], g2 = m->pair_geom2[p];
    target->pair_margin[p] = std::max(m->geom_margin[g1], m->geom_margin[g2]);
    target->pair_gap[p] = std::max(m->geom_gap[g1], m->geom_gap[g2]);
    mjtNum friction[3];
    mjtNum* solref = target->pair_solref + mjNREF * p;
    mjtNum* solimp = target->pair_solimp + mjNIMP * p;
    if (m->geom_priority[g1] != m->geom_priority[g2]) {
      // The geom of higher priority gives every parameter.
      const int g = m->geom_priority[g1] > m->geom_priority[g2] ? g1 : g2;
      target->pair_dim[p] = m->geom_condim[g];
      for (int i = 0; i < 3; ++i) friction[i] = m->geom_friction[3 * g + i];
      for (int i = 0; i < mjNREF; ++i) solref[i] = m->geom_solref[mjNREF * g + i];
      for (int i = 0; i < mjNIMP; ++i) solimp[i] = m->geom_solimp[mjNIMP * g + i];
    } else {
      target->pair_dim[p] = std::max(m->geom_condim[g1], m->geom_condim[g2]);
      for (int i = 0; i < 3; ++i) {
        friction[i] = std::max(m->geom_friction[3 * g1 + i], m->geom_friction[3 * g2 + i]);
      }
      // The weight of g1: by solmix; a solmix below mjMINVAL counts as none.
      const mjtNum s1 = m->geom_solmix[g1], s2 = m->geom_solmix[g2];
      const bool has1 = s1 >= mjMINVAL, has2 = s2 >= mjMINVAL;
      const mjtNum w = has1 && has2 ? s1 / (s1 + s2) : has1 == has2 ? 0.5 : has1 ? 1.0 : 0.0;
      const mjtNum* ref1 = m->geom_solref + mjNREF * g1;
      const mjtNum* ref2 = m->geom_solref + mjNREF * g2;
      const bool standard = ref1[0] > 0 && ref2[0] > 0;  // (time constant, damping ratio)
      for (int i = 0; i < mjNREF; ++i) {
        solref[i] = standard ? w * ref1[i] + (1 - w) * ref2[i] : std::min(ref1[i], ref2[i]);
      }
      for (int i = 0; i < mjNIMP; ++i) {
        solimp[i] = m->geom_solimp[mjNIMP * g1 + i] * w + m->geom_solimp[mjNIMP * g2 + i] * (1 - w);
      }
    }
    // Five friction coefficients: two tangential, one torsional, two rolling.
    mjtNum* f = target->pair_friction + 5 * p;
    f[0] = f[1] = friction[0];
    f[2] = friction[1];
    f[3] = f[4] = friction[2];
  }
}

std::size_t ContactScreen::screen(const mjData* data, mjModel* target) noexcept {
  for (int g : geoms_) keep_[static_cast<std::size_t>(g)] = 0;
  std::size_t in_reach = 0;
  bool all_predefined = true;
  for (std::size_t i = 0; i < pairs_.size(); ++i) {
    const Pair& p = pairs_[i];
    const auto a = static_cast<std::size_t>(p.a), b = static_cast<std::size_t>(p.b);
    // Every pair is bounded (not only until both geoms are kept): the pair mode needs to
    // know all pairs within reach.
    if (distance_bound(data, p.a, p.b) <= p.reach) {
      keep_[a] = 1;
      keep_[b] = 1;
      ++in_reach;
      if (predefined_[i] < 0) all_predefined = false;
    }
  }
  pair_mode_ = pair_mode_possible_ && in_reach <= 1 && all_predefined;
  std::size_t kept = 0;
  for (int b : bodies_) body_kept_[static_cast<std::size_t>(b)] = 0;
  for (int g : geoms_) {
    const bool keep = keep_[static_cast<std::size_t>(g)] != 0;
    target->geom_contype[g] = keep ? model_->geom_contype[g] : 0;
    target->geom_conaffinity[g] = keep ? model_->geom_conaffinity[g] : 0;
    kept += keep ? 1 : 0;
    if (keep) body_kept_[static_cast<std::size_t>(model_->geom_bodyid[g])] = 1;
  }
  // MuJoCo's broad phase works on bodies: it pairs every body that has geoms (their principal
  // axes, a sweep along them) and then tries every geom pair of each body pair, whatever the
  // geoms' contype. A body none of whose geoms is kept shows MuJoCo no geoms for the step, so
  // the broad phase sees only the bodies that may touch something. No stage of mj_step but
  // collision detection reads body_geomnum (kinematics, sensors and the rangefinder's ray go
  // by geom).
  for (int b = 0; b < model_->nbody; ++b) {
    const bool has = body_kept_[static_cast<std::size_t>(b)] != 0;
    target->body_geomnum[b] = has ? model_->body_geomnum[b] : 0;
  }
  return kept;
}

}  // namespace steady::sim
