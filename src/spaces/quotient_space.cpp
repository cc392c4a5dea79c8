#include "qmp/spaces/quotient_space.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <utility>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>

#include "qmp/error.h"

namespace qmp::spaces {
namespace {

namespace ob = ompl::base;
using RealState = ob::RealVectorStateSpace::StateType;
using SO2State = ob::SO2StateSpace::StateType;
using SO3State = ob::SO3StateSpace::StateType;
using SE2State = ob::SE2StateSpace::StateType;
using SE3State = ob::SE3StateSpace::StateType;
using ob::CompoundState;

constexpr const char* kSupported =
    "identity, SE3 -> R3, SE2 -> R2, R^n -> R^m, SE3xR^n -> SE3 | SE3xR^m | R3, "
    "SE2xR^n -> SE2 | SE2xR^m | R2, SO2^n -> SO2^m, with m < n";

/// The shapes a level can have; recognised from OMPL types and structure.
enum class Shape { RealVector, SO2n, SO3, SE2, SE3, SE2Rn, SE3Rn, Other };

struct ShapeInfo {
  Shape shape{Shape::Other};
  unsigned n{0};  // R^n dimension (RealVector, SE2Rn, SE3Rn) or SO2 count (SO2n)
};

bool isLeaf(const ob::StateSpace& s, int type) { return !s.isCompound() && s.getType() == type; }

ShapeInfo classify(const ob::StateSpace& space) {
  const int type = space.getType();
  if (isLeaf(space, ob::STATE_SPACE_REAL_VECTOR)) return {Shape::RealVector, space.getDimension()};
  if (isLeaf(space, ob::STATE_SPACE_SO2)) return {Shape::SO2n, 1};
  if (isLeaf(space, ob::STATE_SPACE_SO3)) return {Shape::SO3, 3};
  if (type == ob::STATE_SPACE_SE2) return {Shape::SE2, 0};
  if (type == ob::STATE_SPACE_SE3) return {Shape::SE3, 0};
  if (!space.isCompound()) return {};
  const auto* compound = space.as<ob::CompoundStateSpace>();
  const unsigned count = compound->getSubspaceCount();
  if (count == 2 && isLeaf(*compound->getSubspace(1), ob::STATE_SPACE_REAL_VECTOR)) {
    const int first = compound->getSubspace(0)->getType();
    const unsigned n = compound->getSubspace(1)->getDimension();
    if (first == ob::STATE_SPACE_SE3) return {Shape::SE3Rn, n};
    if (first == ob::STATE_SPACE_SE2) return {Shape::SE2Rn, n};
  }
  if (count == 0) return {};
  for (unsigned i = 0; i < count; ++i) {
    if (!isLeaf(*compound->getSubspace(i), ob::STATE_SPACE_SO2)) return {};
  }
  return {Shape::SO2n, count};
}

/// Same types, dimensions and compound structure: states have one layout, so
/// copyState works across the two spaces.
bool sameStructure(const ob::StateSpace& a, const ob::StateSpace& b) {
  if (a.getType() != b.getType() || a.isCompound() != b.isCompound() ||
      a.getDimension() != b.getDimension()) {
    return false;
  }
  if (!a.isCompound()) return true;
  const auto* ca = a.as<ob::CompoundStateSpace>();
  const auto* cb = b.as<ob::CompoundStateSpace>();
  if (ca->getSubspaceCount() != cb->getSubspaceCount()) return false;
  for (unsigned i = 0; i < ca->getSubspaceCount(); ++i) {
    if (!sameStructure(*ca->getSubspace(i), *cb->getSubspace(i))) return false;
  }
  return true;
}

/// R^(to-from) whose bounds are coordinates [from, to) of `source`.
std::shared_ptr<ob::RealVectorStateSpace> realFibre(const ob::StateSpace& source, unsigned from,
                                                    unsigned to) {
  const auto& bounds = source.as<ob::RealVectorStateSpace>()->getBounds();
  auto fibre = std::make_shared<ob::RealVectorStateSpace>(to - from);
  ob::RealVectorBounds fibreBounds(to - from);
  for (unsigned i = from; i < to; ++i) {
    fibreBounds.low[i - from] = bounds.low[i];
    fibreBounds.high[i - from] = bounds.high[i];
  }
  fibre->setBounds(fibreBounds);
  return fibre;
}

ob::StateSpacePtr so2Power(unsigned n) {
  if (n == 0) return std::make_shared<ob::RealVectorStateSpace>(0);
  if (n == 1) return std::make_shared<ob::SO2StateSpace>();
  auto compound = std::make_shared<ob::CompoundStateSpace>();
  for (unsigned i = 0; i < n; ++i)
    compound->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
  compound->lock();
  return compound;
}

ob::StateSpacePtr rotationTimesReal(ob::StateSpacePtr rotation, ob::StateSpacePtr real) {
  auto compound = std::make_shared<ob::CompoundStateSpace>();
  compound->addSubspace(std::move(rotation), 1.0);
  compound->addSubspace(std::move(real), 1.0);
  compound->lock();
  return compound;
}

const ob::StateSpace& realPart(const ob::StateSpace& compoundSpace) {
  return *compoundSpace.as<ob::CompoundStateSpace>()->getSubspace(1);
}

// A plain SO2 counts as SO2^1, so both layouts are read through these.
unsigned so2Count(const ob::StateSpace& space) {
  if (space.getType() == ob::STATE_SPACE_SO2) return 1;
  if (!space.isCompound()) return 0;  // the empty fibre
  return space.as<ob::CompoundStateSpace>()->getSubspaceCount();
}
double& angle(const ob::StateSpace& space, ob::State* s, unsigned i) {
  if (space.getType() == ob::STATE_SPACE_SO2) return s->as<SO2State>()->value;
  return s->as<CompoundState>()->as<SO2State>(i)->value;
}
double angle(const ob::StateSpace& space, const ob::State* s, unsigned i) {
  if (space.getType() == ob::STATE_SPACE_SO2) return s->as<SO2State>()->value;
  return s->as<CompoundState>()->as<SO2State>(i)->value;
}

void copyRotation(const SO3State& from, SO3State& to) {
  to.x = from.x;
  to.y = from.y;
  to.z = from.z;
  to.w = from.w;
}
void copySE3(const SE3State& from, SE3State& to) {
  to.setXYZ(from.getX(), from.getY(), from.getZ());
  copyRotation(from.rotation(), to.rotation());
}
void copySE2(const SE2State& from, SE2State& to) {
  to.setXY(from.getX(), from.getY());
  to.setYaw(from.getYaw());
}

const double* realValues(const ob::State* s, unsigned component) {
  return s->as<CompoundState>()->as<RealState>(component)->values;
}
double* realValues(ob::State* s, unsigned component) {
  return s->as<CompoundState>()->as<RealState>(component)->values;
}

/// Product of the leaf measures. OMPL's CompoundStateSpace::getMeasure also
/// multiplies by the component weights (SE2's rotation weight is 0.5), which
/// are distance weights and no part of the fibre's volume.
double unweightedMeasure(const ob::StateSpace& space) {
  if (!space.isCompound()) return space.getMeasure();
  const auto* compound = space.as<ob::CompoundStateSpace>();
  double m = 1.0;
  for (unsigned i = 0; i < compound->getSubspaceCount(); ++i) {
    m *= unweightedMeasure(*compound->getSubspace(i));
  }
  return m;
}

/// R p for the unit quaternion of `r` (normalised here).
std::array<double, 3> rotated(const SO3State& r, const std::array<double, 3>& p) {
  const double n = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w);
  const double x = r.x / n, y = r.y / n, z = r.z / n, w = r.w / n;
  // v + 2 w (q x v) + 2 q x (q x v), q the vector part.
  const double tx = 2.0 * (y * p[2] - z * p[1]);
  const double ty = 2.0 * (z * p[0] - x * p[2]);
  const double tz = 2.0 * (x * p[1] - y * p[0]);
  return {p[0] + w * tx + (y * tz - z * ty), p[1] + w * ty + (z * tx - x * tz),
          p[2] + w * tz + (x * ty - y * tx)};
}

/// The body point's world position: sign +1 projects, -1 lifts.
void placeSE3(const SE3State& x, const std::array<double, 3>& p, double sign, const double* in,
              double* out) {
  const auto rp = rotated(x.rotation(), p);
  for (int i = 0; i < 3; ++i) out[i] = in[i] + sign * rp[static_cast<std::size_t>(i)];
}
void placeSE2(double yaw, const std::array<double, 3>& p, double sign, const double* in,
              double* out) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  out[0] = in[0] + sign * (c * p[0] - s * p[1]);
  out[1] = in[1] + sign * (s * p[0] + c * p[1]);
}

}  // namespace

BodyPointSpace::BodyPointSpace(unsigned dimension, const std::array<double, 3>& bodyPoint)
    : ob::RealVectorStateSpace(dimension), bodyPoint_(bodyPoint) {
  if (dimension != 2 && dimension != 3) {
    throw std::invalid_argument("BodyPointSpace: the dimension must be 2 or 3");
  }
}

std::string describeSpace(const ob::StateSpace& space) {
  const ShapeInfo info = classify(space);
  switch (info.shape) {
    case Shape::RealVector:
      return "R" + std::to_string(info.n);
    case Shape::SO2n:
      return space.isCompound() ? "SO2^" + std::to_string(info.n) : "SO2";
    case Shape::SO3:
      return "SO3";
    case Shape::SE2:
      return "SE2";
    case Shape::SE3:
      return "SE3";
    case Shape::SE2Rn:
      return "SE2xR" + std::to_string(info.n);
    case Shape::SE3Rn:
      return "SE3xR" + std::to_string(info.n);
    case Shape::Other:
      break;
  }
  if (space.isCompound()) {
    const auto* compound = space.as<ob::CompoundStateSpace>();
    std::string name;
    for (unsigned i = 0; i < compound->getSubspaceCount(); ++i) {
      if (i > 0) name += "x";
      name += describeSpace(*compound->getSubspace(i));
    }
    return name.empty() ? "()" : name;
  }
  switch (space.getType()) {
    case ob::STATE_SPACE_TIME:
      return "Time";
    case ob::STATE_SPACE_DISCRETE:
      return "Discrete";
    default:
      return "unknown space '" + space.getName() + "'";
  }
}

QuotientSpace::QuotientSpace(ob::StateSpacePtr bundle, ob::StateSpacePtr base)
    : bundle_(std::move(bundle)), base_(std::move(base)) {
  if (!bundle_) throw std::invalid_argument("QuotientSpace: the bundle space is null");
  if (!base_) {
    kind_ = QuotientKind::First;
    fibre_ = bundle_;
    fibreDim_ = bundle_->getDimension();
    return;
  }
  if (sameStructure(*bundle_, *base_)) {
    kind_ = QuotientKind::Identity;
    fibre_ = std::make_shared<ob::RealVectorStateSpace>(0);
    return;
  }

  const ShapeInfo b = classify(*bundle_);
  const ShapeInfo s = classify(*base_);
  const bool realBase = s.shape == Shape::RealVector;
  switch (b.shape) {
    case Shape::SE3:
      if (realBase && s.n == 3) {
        kind_ = QuotientKind::SE3_R3;
        fibre_ = std::make_shared<ob::SO3StateSpace>();
      }
      break;
    case Shape::SE2:
      if (realBase && s.n == 2) {
        kind_ = QuotientKind::SE2_R2;
        fibre_ = std::make_shared<ob::SO2StateSpace>();
      }
      break;
    case Shape::RealVector:
      if (realBase && s.n < b.n) {
        kind_ = QuotientKind::Rn_Rm;
        fibre_ = realFibre(*bundle_, s.n, b.n);
        baseRealDim_ = s.n;
      }
      break;
    case Shape::SE3Rn:
      if (s.shape == Shape::SE3) {
        kind_ = QuotientKind::SE3Rn_SE3;
        fibre_ = realFibre(realPart(*bundle_), 0, b.n);
      } else if (s.shape == Shape::SE3Rn && s.n < b.n) {
        kind_ = QuotientKind::SE3Rn_SE3Rm;
        fibre_ = realFibre(realPart(*bundle_), s.n, b.n);
        baseRealDim_ = s.n;
      } else if (realBase && s.n == 3) {
        kind_ = QuotientKind::SE3Rn_R3;
        fibre_ = rotationTimesReal(std::make_shared<ob::SO3StateSpace>(),
                                   realFibre(realPart(*bundle_), 0, b.n));
      }
      break;
    case Shape::SE2Rn:
      if (s.shape == Shape::SE2) {
        kind_ = QuotientKind::SE2Rn_SE2;
        fibre_ = realFibre(realPart(*bundle_), 0, b.n);
      } else if (s.shape == Shape::SE2Rn && s.n < b.n) {
        kind_ = QuotientKind::SE2Rn_SE2Rm;
        fibre_ = realFibre(realPart(*bundle_), s.n, b.n);
        baseRealDim_ = s.n;
      } else if (realBase && s.n == 2) {
        kind_ = QuotientKind::SE2Rn_R2;
        fibre_ = rotationTimesReal(std::make_shared<ob::SO2StateSpace>(),
                                   realFibre(realPart(*bundle_), 0, b.n));
      }
      break;
    case Shape::SO2n:
      // m == n only reaches here when one side is a plain SO2 and the other a
      // compound of one SO2: same shape, different state layout.
      if (s.shape == Shape::SO2n && s.n <= b.n) {
        kind_ = QuotientKind::SO2n_SO2m;
        fibre_ = so2Power(b.n - s.n);
      }
      break;
    case Shape::SO3:
    case Shape::Other:
      break;
  }
  if (!fibre_) {
    throw InputError("unsupported quotient: " + describeSpace(*bundle_) + " -> " +
                     describeSpace(*base_) +
                     " (levels must nest, the base taking the bundle's first coordinates; "
                     "supported: " +
                     kSupported + ")");
  }
  fibreDim_ = fibre_->getDimension();
  if (const auto* point = dynamic_cast<const BodyPointSpace*>(base_.get())) {
    bodyPoint_ = point->bodyPoint();
  }
}

double QuotientSpace::fibreMeasure() const {
  if (fibreDim_ == 0) return 1.0;
  return unweightedMeasure(*fibre_);
}

void QuotientSpace::project(const ob::State* q, ob::State* p) const {
  const unsigned m = baseRealDim_;
  switch (kind_) {
    case QuotientKind::First:
      throw std::logic_error("QuotientSpace::project: the first level has no base");
    case QuotientKind::Identity:
      base_->copyState(p, q);
      return;
    case QuotientKind::SE3_R3: {
      const auto* x = q->as<SE3State>();
      const double xyz[3] = {x->getX(), x->getY(), x->getZ()};
      placeSE3(*x, bodyPoint_, 1.0, xyz, p->as<RealState>()->values);
      return;
    }
    case QuotientKind::SE2_R2: {
      const auto* x = q->as<SE2State>();
      const double xy[2] = {x->getX(), x->getY()};
      placeSE2(x->getYaw(), bodyPoint_, 1.0, xy, p->as<RealState>()->values);
      return;
    }
    case QuotientKind::Rn_Rm:
      std::copy_n(q->as<RealState>()->values, m, p->as<RealState>()->values);
      return;
    case QuotientKind::SE3Rn_SE3:
      copySE3(*q->as<CompoundState>()->as<SE3State>(0), *p->as<SE3State>());
      return;
    case QuotientKind::SE3Rn_SE3Rm:
      copySE3(*q->as<CompoundState>()->as<SE3State>(0), *p->as<CompoundState>()->as<SE3State>(0));
      std::copy_n(realValues(q, 1), m, realValues(p, 1));
      return;
    case QuotientKind::SE3Rn_R3: {
      const auto* x = q->as<CompoundState>()->as<SE3State>(0);
      const double xyz[3] = {x->getX(), x->getY(), x->getZ()};
      placeSE3(*x, bodyPoint_, 1.0, xyz, p->as<RealState>()->values);
      return;
    }
    case QuotientKind::SE2Rn_SE2:
      copySE2(*q->as<CompoundState>()->as<SE2State>(0), *p->as<SE2State>());
      return;
    case QuotientKind::SE2Rn_SE2Rm:
      copySE2(*q->as<CompoundState>()->as<SE2State>(0), *p->as<CompoundState>()->as<SE2State>(0));
      std::copy_n(realValues(q, 1), m, realValues(p, 1));
      return;
    case QuotientKind::SE2Rn_R2: {
      const auto* x = q->as<CompoundState>()->as<SE2State>(0);
      const double xy[2] = {x->getX(), x->getY()};
      placeSE2(x->getYaw(), bodyPoint_, 1.0, xy, p->as<RealState>()->values);
      return;
    }
    case QuotientKind::SO2n_SO2m: {
      const unsigned baseCount = so2Count(*base_);
      for (unsigned i = 0; i < baseCount; ++i) angle(*base_, p, i) = angle(*bundle_, q, i);
      return;
    }
  }
}

void QuotientSpace::projectFibre(const ob::State* q, ob::State* c) const {
  const unsigned m = baseRealDim_;
  switch (kind_) {
    case QuotientKind::First:
      bundle_->copyState(c, q);
      return;
    case QuotientKind::Identity:
      return;
    case QuotientKind::SE3_R3:
      copyRotation(q->as<SE3State>()->rotation(), *c->as<SO3State>());
      return;
    case QuotientKind::SE2_R2:
      c->as<SO2State>()->value = q->as<SE2State>()->getYaw();
      return;
    case QuotientKind::Rn_Rm:
      std::copy_n(q->as<RealState>()->values + m, fibreDim_, c->as<RealState>()->values);
      return;
    case QuotientKind::SE3Rn_SE3:
    case QuotientKind::SE2Rn_SE2:
      std::copy_n(realValues(q, 1), fibreDim_, c->as<RealState>()->values);
      return;
    case QuotientKind::SE3Rn_SE3Rm:
    case QuotientKind::SE2Rn_SE2Rm:
      std::copy_n(realValues(q, 1) + m, fibreDim_, c->as<RealState>()->values);
      return;
    case QuotientKind::SE3Rn_R3:
      copyRotation(q->as<CompoundState>()->as<SE3State>(0)->rotation(),
                   *c->as<CompoundState>()->as<SO3State>(0));
      std::copy_n(realValues(q, 1), fibreDim_ - 3, realValues(c, 1));
      return;
    case QuotientKind::SE2Rn_R2:
      c->as<CompoundState>()->as<SO2State>(0)->value =
          q->as<CompoundState>()->as<SE2State>(0)->getYaw();
      std::copy_n(realValues(q, 1), fibreDim_ - 1, realValues(c, 1));
      return;
    case QuotientKind::SO2n_SO2m: {
      const unsigned baseCount = so2Count(*base_);
      for (unsigned i = 0; i < fibreDim_; ++i) {
        angle(*fibre_, c, i) = angle(*bundle_, q, baseCount + i);
      }
      return;
    }
  }
}

void QuotientSpace::lift(const ob::State* p, const ob::State* c, ob::State* q) const {
  const unsigned m = baseRealDim_;
  switch (kind_) {
    case QuotientKind::First:
      bundle_->copyState(q, c);
      return;
    case QuotientKind::Identity:
      bundle_->copyState(q, p);
      return;
    case QuotientKind::SE3_R3: {
      auto* x = q->as<SE3State>();
      copyRotation(*c->as<SO3State>(), x->rotation());
      double xyz[3];
      placeSE3(*x, bodyPoint_, -1.0, p->as<RealState>()->values, xyz);
      x->setXYZ(xyz[0], xyz[1], xyz[2]);
      return;
    }
    case QuotientKind::SE2_R2: {
      auto* x = q->as<SE2State>();
      x->setYaw(c->as<SO2State>()->value);
      double xy[2];
      placeSE2(x->getYaw(), bodyPoint_, -1.0, p->as<RealState>()->values, xy);
      x->setXY(xy[0], xy[1]);
      return;
    }
    case QuotientKind::Rn_Rm: {
      double* v = q->as<RealState>()->values;
      std::copy_n(p->as<RealState>()->values, m, v);
      std::copy_n(c->as<RealState>()->values, fibreDim_, v + m);
      return;
    }
    case QuotientKind::SE3Rn_SE3:
      copySE3(*p->as<SE3State>(), *q->as<CompoundState>()->as<SE3State>(0));
      std::copy_n(c->as<RealState>()->values, fibreDim_, realValues(q, 1));
      return;
    case QuotientKind::SE3Rn_SE3Rm:
      copySE3(*p->as<CompoundState>()->as<SE3State>(0), *q->as<CompoundState>()->as<SE3State>(0));
      std::copy_n(realValues(p, 1), m, realValues(q, 1));
      std::copy_n(c->as<RealState>()->values, fibreDim_, realValues(q, 1) + m);
      return;
    case QuotientKind::SE3Rn_R3: {
      auto* x = q->as<CompoundState>()->as<SE3State>(0);
      copyRotation(*c->as<CompoundState>()->as<SO3State>(0), x->rotation());
      double xyz[3];
      placeSE3(*x, bodyPoint_, -1.0, p->as<RealState>()->values, xyz);
      x->setXYZ(xyz[0], xyz[1], xyz[2]);
      std::copy_n(realValues(c, 1), fibreDim_ - 3, realValues(q, 1));
      return;
    }
    case QuotientKind::SE2Rn_SE2:
      copySE2(*p->as<SE2State>(), *q->as<CompoundState>()->as<SE2State>(0));
      std::copy_n(c->as<RealState>()->values, fibreDim_, realValues(q, 1));
      return;
    case QuotientKind::SE2Rn_SE2Rm:
      copySE2(*p->as<CompoundState>()->as<SE2State>(0), *q->as<CompoundState>()->as<SE2State>(0));
      std::copy_n(realValues(p, 1), m, realValues(q, 1));
      std::copy_n(c->as<RealState>()->values, fibreDim_, realValues(q, 1) + m);
      return;
    case QuotientKind::SE2Rn_R2: {
      auto* x = q->as<CompoundState>()->as<SE2State>(0);
      x->setYaw(c->as<CompoundState>()->as<SO2State>(0)->value);
      double xy[2];
      placeSE2(x->getYaw(), bodyPoint_, -1.0, p->as<RealState>()->values, xy);
      x->setXY(xy[0], xy[1]);
      std::copy_n(realValues(c, 1), fibreDim_ - 1, realValues(q, 1));
      return;
    }
    case QuotientKind::SO2n_SO2m: {
      const unsigned baseCount = so2Count(*base_);
      for (unsigned i = 0; i < baseCount; ++i) angle(*bundle_, q, i) = angle(*base_, p, i);
      for (unsigned i = 0; i < fibreDim_; ++i) {
        angle(*bundle_, q, baseCount + i) = angle(*fibre_, c, i);
      }
      return;
    }
  }
}

std::string QuotientSpace::describe() const {
  const std::string fibre = fibreDim_ == 0 ? "empty" : describeSpace(*fibre_);
  if (!base_) return describeSpace(*bundle_) + " (first level, fibre " + fibre + ")";
  std::string point;
  if (bodyPoint_ != std::array<double, 3>{{0.0, 0.0, 0.0}}) {
    point = ", body point (" + std::to_string(bodyPoint_[0]) + ", " +
            std::to_string(bodyPoint_[1]) + ", " + std::to_string(bodyPoint_[2]) + ")";
  }
  return describeSpace(*bundle_) + " -> " + describeSpace(*base_) + " (fibre " + fibre + point +
         ")";
}

}  // namespace qmp::spaces
