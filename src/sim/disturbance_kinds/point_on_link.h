// The fields shared by the kinds that push at a point of a link (force_at_point, impulse): the
// link by name, the point and the pushing vector, each in the link or the world frame.
#pragma once

#include <string>

#include "cartpole/core/name_lists.h"
#include "cartpole/core/error.h"
#include "cartpole/sim/disturbance_registry.h"

namespace cartpole {

struct PointOnLink {
  std::string link_name;
  SourceLocation link_location;  // of the `link` key, for the binding error
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Frame point_frame = Frame::link;
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();  // force [N] or impulse [N·s]
  Frame vector_frame = Frame::world;

  // The link's index in `model`; throws naming the scenario key and the model's links otherwise.
  int link_index(const ModelDescription& model) const {
    const int index = model.find_link(link_name);
    if (index >= 0 && model.body_of_link(index) == model.base_link) {
      // The fixed base (and what is welded to it) is the world: a push on it would move nothing.
      throw Error(link_location, "link '" + link_name + "' is " +
                  (index == model.base_link ? std::string("the fixed base") : "welded to the fixed base '" +
                                                                                  model.links[static_cast<size_t>(model.base_link)].name + "'") +
                  " of " + model.source_path + ", which does not move: a force on it would be ignored; push the cart ('" +
                  model.links[static_cast<size_t>(model.cart_link)].name + "'), the pole ('" +
                  model.links[static_cast<size_t>(model.pole_link)].name + "') or a link fixed to them");
    }
    if (index >= 0) return index;
    std::vector<std::string> names;
    std::string known;
    for (const Link& link : model.links) {
      names.push_back(link.name);
      known += (known.empty() ? "" : ", ") + link.name;
    }
    throw Error(link_location, "link '" + link_name + "' is not in " + model.source_path,
                did_you_mean_hint(link_name, names), "; links: " + known);
  }

  DisturbanceDrawing drawing(int link) const {
    DisturbanceDrawing d;
    d.anchor = DisturbanceDrawing::Anchor::link_point;
    d.link = link;
    d.point = {point.x(), point.y(), point.z()};
    d.point_in_world = point_frame == Frame::world;
    d.direction = {vector.x(), vector.y(), vector.z()};
    d.direction_in_world = vector_frame == Frame::world;
    return d;
  }

  // link, point, point_frame, `vector_key` and `vector_key`_frame; the defaults are the
  // initializers above.
  static FieldTable<PointOnLink> fields(const std::string& vector_key, const std::string& unit,
                                        const std::string& meaning) {
    const std::vector<std::pair<std::string, Frame>> frames = {{"link", Frame::link}, {"world", Frame::world}};
    FieldSpec<PointOnLink> link{{"link", "", std::nullopt, "name of the link pushed"},
                                [](PointOnLink& p, FieldSource& source) {
                                  p.link_name = source.text("link", std::nullopt);
                                  p.link_location = source.location("link");
                                }};
    // Appended, not operator+: GCC 12 warns falsely (-Wrestrict) on "literal" + string at -O3.
    std::string frame_key = vector_key, frame_meaning = "frame of ";
    frame_key.append("_frame");
    frame_meaning.append(vector_key);
    return FieldTable<PointOnLink>(
        {std::move(link), vector3_field("point", "m", &PointOnLink::point, "point of application"),
         choice_field("point_frame", &PointOnLink::point_frame, frames, "frame of point"),
         vector3_field(vector_key, unit, &PointOnLink::vector, meaning, Presence::required),
         choice_field(frame_key, &PointOnLink::vector_frame, frames, frame_meaning)});
  }
};

}  // namespace cartpole
