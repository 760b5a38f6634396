// The vertex optimiser behind optimise_worst_hexes and lift_minimum (smooth/quality_optimisation.h): one class,
// its single-vertex moves in quality_optimisation.cpp and the lift's joint moves in joint_lift.cpp. Internal to
// the smoothing stage.
//
// Arithmetic: positions and objectives in floating point; every kept move passes the move gate (exact validity).
#pragma once
#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"
#include "features/feature_curves.h"
#include "features/feature_detection.h"
#include "features/interface_quads.h"
#include "octree/surface_index.h"
#include "smooth/csr.h"
#include "smooth/quality_optimisation.h"

namespace hexref::detail {

inline constexpr int32_t kStays = -2, kVolume = -1;  // otherwise: the 0-based object of a movable interface vertex
inline constexpr size_t kGroupVertices = 32;         // the joint move's largest group

inline constexpr double kCapMargin = 0.05;           // the joint move's caps bind within this of them

// A function of one hex the joint move's ascent raises: a scaled Jacobian sample (0-8: corners, centre), or the
// headroom 1 - value / cap of its condition number or edge ratio.
struct HexFunction {
  static constexpr int kCondition = 9, kEdgeRatio = 10;
  uint32_t hex;
  int what;
  double cap;
};

// What a joint move did: nothing, a move, or a move found only with the shape caps among the functions.
enum class JointMove { None, Kept, KeptWithCaps };

class Optimiser {
 public:
  Optimiser(HexMesh& mesh, const Box3& domain, const InterfaceSet& iface, const std::vector<FeatureTag>& tags,
            const SurfaceIndex& surfaces, const OptimiseOptions& options, OptimiseStats& stats,
            const std::vector<FeatureCurves>& curves, const Csr* around);

  // Gauss-Seidel: worst hex first (then hex index), its vertices in id order, each vertex once per sweep.
  void run(const std::vector<char>& focus);

  // The lift (header): rounds over the hexes near the minimum, their qualities kept up to date move by move.
  void lift(const LiftOptions& options, LiftStats& stats);

 private:
  void classify(const Box3& domain, const InterfaceSet& iface, const std::vector<FeatureTag>& tags);

  // The smallest scaled Jacobian of the hexes around v with v at p (which = the hex attaining it).
  double local_min(uint32_t v, const Vec3& p, uint32_t* which = nullptr) const;

  // Whether every hex around v, with v at p, has a scaled Jacobian above floor; stops at the first that has not
  // (tried first: hint, the likeliest to fail). When true, *minimum is their smallest, exactly local_min(v, p).
  bool all_above(uint32_t v, const Vec3& p, double floor, uint32_t hint, double* minimum) const;

  double hex_quality_with(uint32_t e, uint32_t v, const Vec3& p) const;

  double mean_edge_length(uint32_t v) const;

  // The distance from p to the creases of v's object (INFINITY beyond the curves' radius).
  double crease_distance(uint32_t v, const Vec3& p) const;

  Vec3 place(uint32_t v, const Vec3& p) const;

  // The best pattern-search position for v (largest step first; the first step length with an improving
  // direction is taken) and its gain in the minimum scaled Jacobian of v's hexes (0: no improving move).
  double best_move(uint32_t v, Vec3& out) const;

  // The gradient of hex e's scaled Jacobian in v's position (central differences, step eps).
  Vec3 quality_gradient(uint32_t e, uint32_t v, const Vec3& at, double eps) const;

  // Unit directions that raise the minimum of v's lowest hexes (those within margin of the lowest, at most 4):
  // each one's gradient, and for each pair the shortest vector of the segment between their gradients (the
  // steepest ascent of the pair's minimum) and the sum of their unit gradients.
  std::vector<Vec3> ascent_directions(uint32_t v, double lowest, double margin, double eps) const;

  // The mean over v's hexes of their scaled Jacobians clamped at target, with v at p.
  double clamped_mean(uint32_t v, const Vec3& p, double target) const;

  // The lift's move of v (header): the position, over every step length and direction, with the largest clamped
  // mean among those keeping the minimum of v's hexes; kept when the mean rises and the gate passes.
  bool lift_vertex(uint32_t v, const LiftOptions& options);

  // The movable vertices of the group around hex e: its own corners and those of the hexes sharing a corner with
  // it whose scaled Jacobian is within margin of e's (at most kGroupVertices, ascending ids).
  std::vector<uint32_t> group_vertices(uint32_t e, double margin, const std::vector<double>& q) const;

  // Where a group vertex goes for p, as a displacement from where it is (the distance fit may have left an
  // interface vertex off its surface: a joint move keeps that offset instead of undoing it): a crease vertex by
  // the move of its nearest crease point, a smooth interface vertex by the move of its projection, the others as
  // place().
  Vec3 place_in_group(uint32_t v, const Vec3& p) const;

  double function_value(const HexFunction& f) const;
  // The functions' gradients in the group's coordinates, each vertex's part in units of its length (central
  // differences through place_in_group; the mesh is left as it was).
  std::vector<std::vector<double>> function_gradients(const std::vector<uint32_t>& group,
                                                      const std::vector<Vec3>& start,
                                                      const std::vector<double>& length,
                                                      const std::vector<HexFunction>& functions);

  // The shortest edge of the hexes around v (the joint move's unit for v).
  double shortest_edge(uint32_t v) const;

  // The hexes around any of the vertices (ascending, once each).
  std::vector<uint32_t> hexes_around(const std::vector<uint32_t>& vertices) const;

  double minimum_of(const std::vector<uint32_t>& hexes) const;

  // The lift's joint move (header): the group's vertices move together along the steepest ascent of the minimum of
  // the lowest hexes around them (the shortest vector of the convex hull of their gradients, each vertex's part in
  // units of its shortest_edge), the step length that most raises the minimum of all their hexes; kept when
  // that minimum strictly rises, no crease vertex moves away from the creases, and the gate passes. Fallbacks: the
  // crease vertices held, every interface vertex held, then the shape caps' headroom among the functions.
  JointMove lift_group(uint32_t e, const LiftOptions& options, std::vector<double>& q);

  // One direction of the joint move (lift_group): the shortest vector of the hull of the gradients, the step
  // lengths 1/4 ... 1/4096 of each vertex's unit (shortest_edge), the two best kept to be gated.
  bool try_group_direction(const std::vector<uint32_t>& group, const std::vector<uint32_t>& hexes,
                           const std::vector<Vec3>& start, const std::vector<double>& length,
                           const std::vector<std::vector<double>>& gradients, double f0, std::vector<double>& q);

  // Moves v to its best position when that raises the minimum of its hexes (the search decided it, in floating
  // point) and the gate passes: every hex stays certified valid, within the shape caps when they are set.
  int improve(uint32_t v);

  HexMesh& m_;
  const SurfaceIndex& surfaces_;
  const OptimiseOptions& options_;
  OptimiseStats& stats_;
  const Csr own_;  // empty when the caller gave the hexes around each vertex
  const std::vector<uint32_t>& start_;  // CSR: the hexes around each vertex
  const std::vector<uint32_t>& items_;
  std::vector<int32_t> role_;
  std::vector<uint8_t> fixed_axes_;  // per vertex: bit a set when it lies on a box plane normal to axis a
  const std::vector<FeatureCurves>& curves_;
  std::vector<uint32_t> guarded_;  // ascending: crease vertices, kept from moving away from the creases
};

}  // namespace hexref::detail
