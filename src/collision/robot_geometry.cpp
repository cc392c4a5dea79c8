#include "qmp/collision/robot_geometry.h"

#include <algorithm>
#include <cmath>

namespace qmp::collision {

RobotGeometry::RobotGeometry(const robot::Model& model, ShapeFactory& factory) {
  begin_.reserve(model.links.size() + 1);
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    begin_.push_back(static_cast<int>(shapes_.size()));
    const robot::Link& link = model.links[i];
    for (const robot::Geometry& g : link.collision) {
      LinkShape s;
      s.link = static_cast<int>(i);
      s.shape = factory.make(g, "link '" + link.name + "'");
      s.origin = g.origin;
      shapes_.push_back(std::move(s));
    }
  }
  begin_.push_back(static_cast<int>(shapes_.size()));
}

RobotGeometry::RobotGeometry(const robot::Model& model) {
  ShapeFactory factory;
  *this = RobotGeometry(model, factory);
}

double thinnestPart(const RobotGeometry& geometry, const std::vector<bool>& activeLinks) {
  double thinnest = INFINITY;
  for (const LinkShape& s : geometry.shapes()) {
    if (!activeLinks.empty() && !activeLinks[static_cast<std::size_t>(s.link)]) continue;
    if (s.shape.thinnest > 0.0) thinnest = std::min(thinnest, s.shape.thinnest);
  }
  return thinnest;
}

}  // namespace qmp::collision
