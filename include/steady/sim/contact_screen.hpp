#pragma once
// A broad phase of our own, in front of MuJoCo's: it proves, from the geoms' bounding spheres,
// planes and boxes, that a geom cannot touch anything in the next physics step, and takes such
// geoms out of MuJoCo's collision detection for that step. MuJoCo's collision stage (broad
// phase, principal axes, convex narrow phase) was half of the cost of mj_step on the arm; most
// of the time no link is anywhere near the table.
//
//   (geom_xpos, geom_xmat of the last step, geom sizes) => keep[g]: g may be within reach
//
// Exactness: a geom is dropped only when the lower bound of its distance to every geom it could
// collide with exceeds both margins plus `safety`; MuJoCo would find no contact for it, so the
// contact list, and every later stage, are the same as with all geoms, as long as no geom has
// moved by more than `safety` since the poses the screen read. MujocoArm screens again before
// that can happen: a rotation by Δq_j about joint j moves a point at most L |Δq_j|, L the
// chain's reach (travel_reach()), so Σ_steps h L Σ_j |q̇_j| bounds every geom's travel.
//
// Lower bounds of the distance between two geoms a and b, with c the centre and r the bounding
// radius (geom_rbound) of a geom:
//   plane p, other o:  n_p · (c_o − c_p) − r_o        (n_p: the plane's z axis; below it: < 0)
//   box x, other o:    |c_o − closest point of x to c_o| − r_o
//   otherwise:         |c_a − c_b| − r_a − r_b

#include <cstddef>
#include <vector>

struct mjModel_;
struct mjData_;

namespace steady::sim {

class ContactScreen {
 public:
  static constexpr double kSafety = 0.001;  ///< [m], see above

  /// Reads which geom pairs can collide at all (contype/conaffinity, not the same body, not
  /// both fixed to the world). `model` is the reference; it is not changed.
  explicit ContactScreen(const mjModel_* model);

  /// Writes, for the next step, each geom's contype/conaffinity into `target` (a copy of the
  /// reference model): the reference values for a geom that may be in reach, 0 for one that
  /// cannot be, and each body's geomnum: the reference's for a body with a kept geom, 0 for
  /// the others (MuJoCo's broad phase then leaves them out). Returns the number of geoms
  /// kept (0: no contact is possible in the step).
  /// No allocation.
  std::size_t screen(const mjData_* data, mjModel_* target) noexcept;

  /// Gives each of `target`'s predefined pairs (MJCF <contact><pair>) the contact parameters
  /// MuJoCo's dynamic collision would give that geom pair (margin and gap the larger, condim,
  /// friction, solref and solimp by priority or mixed by solmix), so that colliding the pair
  /// as a predefined one makes the same contacts. Only for a model whose own collision mode
  /// is "dynamic" (predefined pairs otherwise unused): else pair_mode() stays false.
  void prepare(mjModel_* target) const noexcept;

  /// After screen(): true when at most one geom pair is within reach and every pair within
  /// reach is a predefined one. Colliding only the predefined pairs (mjCOL_PAIR, no broad
  /// phase) then finds exactly the contacts of the full detection, in the same order.
  bool pair_mode() const noexcept { return pair_mode_; }

  /// L: a bound on the distance of any point of a collidable geom from any joint's axis (the
  /// sum of the bodies' and joints' offsets along the tree plus the largest geom offset and
  /// bounding radius).
  double travel_reach() const noexcept { return travel_reach_; }

  /// The lower bound on the distance between geoms a and b (see above), from their poses in
  /// `data`. For tests and for screen().
  double distance_bound(const mjData_* data, int a, int b) const noexcept;

 private:
  struct Pair {
    int a;
    int b;
    double reach;  ///< both margins + kSafety
  };
  const mjModel_* model_;
  double travel_reach_{0.0};
  std::vector<Pair> pairs_;         ///< every pair that can collide; sized once
  std::vector<int> predefined_;     ///< by pair: its index among the model's pairs, or -1
  bool pair_mode_possible_{false};  ///< dynamic mode and every predefined pair in pairs_
  bool pair_mode_{false};
  std::vector<int> geoms_;                ///< every geom in a pair
  std::vector<unsigned char> keep_;       ///< scratch of screen(), one per geom; sized once
  std::vector<int> bodies_;               ///< every body with a geom in a pair
  std::vector<unsigned char> body_kept_;  ///< scratch of screen(), one per body; sized once
};

}  // namespace steady::sim
