/// @file
/// @brief The quotient map between two consecutive levels, M_{k-1} = M_k / C_k.
///
/// A QuotientSpace is built from the bundle space M_k (the level's own
/// configuration space) and the base space M_{k-1} (the level below). It
/// computes the fibre space C_k and the three maps of the paper:
///   project:      M_k -> M_{k-1}
///   projectFibre: M_k -> C_k
///   lift:         M_{k-1} x C_k -> M_k
/// For the first level there is no base: the fibre is M_1 itself, project is
/// undefined and lift copies the fibre.
///
/// Supported pairs (bundle -> base), with the fibre in brackets:
///   identity [empty]; SE3 -> R3 [SO3]; SE2 -> R2 [SO2]; R^n -> R^m [R^(n-m)];
///   SE3xR^n -> SE3 [R^n]; SE3xR^n -> SE3xR^m [R^(n-m)]; SE3xR^n -> R3 [SO3xR^n];
///   SE2xR^n -> SE2 [R^n]; SE2xR^n -> SE2xR^m [R^(n-m)]; SE2xR^n -> R2 [SO2xR^n];
///   SO2^n -> SO2^m [SO2^(n-m)], where SO2^n is a compound of n SO2 spaces
///   (or one SO2 for n = 1).
/// The base always takes the first coordinates of the bundle. Any other pair
/// throws InputError naming both spaces.
///
/// A base R3 (R2) that is a BodyPointSpace holds the position of a point p
/// of the body, given in the body frame, rather than of its origin: the maps
/// SE3 -> R3 (and SE3xR^n -> R3, SE2 -> R2, SE2xR^n -> R2) then project
/// (x, R) to x + R p and lift (y, R) to (y - R p, R).
#pragma once

#include <array>
#include <string>

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace qmp::spaces {

/// R2 or R3 whose state is where the body point `bodyPoint` (body frame;
/// in R2 its z is unused) is in the world. Otherwise a RealVectorStateSpace.
class BodyPointSpace : public ompl::base::RealVectorStateSpace {
 public:
  BodyPointSpace(unsigned dimension, const std::array<double, 3>& bodyPoint);
  const std::array<double, 3>& bodyPoint() const { return bodyPoint_; }

 private:
  std::array<double, 3> bodyPoint_;
};

enum class QuotientKind {
  First,     ///< level 1: no base, fibre = bundle
  Identity,  ///< bundle == base, empty fibre
  SE3_R3,
  SE2_R2,
  Rn_Rm,
  SE3Rn_SE3,
  SE3Rn_SE3Rm,
  SE3Rn_R3,
  SE2Rn_SE2,
  SE2Rn_SE2Rm,
  SE2Rn_R2,
  SO2n_SO2m,
};

/// Human-readable name of a space's shape, e.g. "SE3xR4", "R3", "SO2^2".
std::string describeSpace(const ompl::base::StateSpace& space);

class QuotientSpace {
 public:
  /// @param bundle M_k. @param base M_{k-1}, or nullptr for the first level.
  /// @throws InputError if the pair is not a supported quotient.
  QuotientSpace(ompl::base::StateSpacePtr bundle, ompl::base::StateSpacePtr base);

  const ompl::base::StateSpacePtr& bundle() const { return bundle_; }
  const ompl::base::StateSpacePtr& base() const { return base_; }
  /// C_k. For the identity it is a zero-dimensional RealVectorStateSpace.
  const ompl::base::StateSpacePtr& fibre() const { return fibre_; }
  QuotientKind kind() const { return kind_; }
  bool hasBase() const { return static_cast<bool>(base_); }
  unsigned fibreDimension() const { return fibreDim_; }

  /// mu(C_k): the fibre space's measure; 1 for an empty fibre.
  double fibreMeasure() const;

  void project(const ompl::base::State* q, ompl::base::State* p) const;
  void projectFibre(const ompl::base::State* q, ompl::base::State* c) const;
  void lift(const ompl::base::State* p, const ompl::base::State* c, ompl::base::State* q) const;

  /// "SE3xR4 -> SE3 (fibre R4)"
  std::string describe() const;

 private:
  ompl::base::StateSpacePtr bundle_, base_, fibre_;
  QuotientKind kind_{QuotientKind::First};
  unsigned fibreDim_{0};
  unsigned baseRealDim_{0};                           // number of R^n coordinates the base keeps
  std::array<double, 3> bodyPoint_{{0.0, 0.0, 0.0}};  // of a BodyPointSpace base
};

}  // namespace qmp::spaces
