// The fields shared by the kinds that push at a point of a link (force_at_point, impulse): the
// link by name, the point and the pushing vector, each in the link or the world frame.
#pragma once

#include <string>

#include "cartpole/core/name_lists.h"
#include "cartpole/core/error.h"
#include "src/sim/disturbance_registry.h"

namespace cartpole {

struct PointOnLink {
  std::string link_name;
  std::string where;  // of the `link` key, for the binding error
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Frame point_frame = Frame::link;
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();  // force [N] or impulse [N·s]
  Frame vector_frame = Frame::world;

  // Reads link, point, point_frame, `vector_key` and `vector_key`_frame.
  static PointOnLink read(YamlReader& r, const std::string& vector_key, const std::string& unit) {
    auto frame = [&r](const std::string& key, const std::string& default_frame) {
      return r.choice(key, {"world", "link"}, default_frame) == "world" ? Frame::world : Frame::link;
    };
    PointOnLink p;  // its initializers are the defaults, as fields() states them
    p.link_name = r.text("link", std::nullopt);
    p.where = r.where("link");
    p.point = r.vector3("point", p.point, "m");
    p.point_frame = frame("point_frame", p.point_frame == Frame::world ? "world" : "link");
    p.vector = r.vector3(vector_key, std::nullopt, unit);
    p.vector_frame = frame(vector_key + "_frame", p.vector_frame == Frame::world ? "world" : "link");
    return p;
  }

  // The link's index in `model`; throws naming the scenario key and the model's links otherwise.
  int link_index(const ModelDescription& model) const {
    const int index = model.find_link(link_name);
    if (index >= 0 && model.body_of_link(index) == model.base_link) {
      // The fixed base (and what is welded to it) is the world: a push on it would move nothing.
      throw Error(where + ": link '" + link_name + "' is " +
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
    throw Error(where + ": link '" + link_name + "' is not in " + model.source_path + did_you_mean(link_name, names) +
                "; links: " + known);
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

  static std::vector<FieldInfo> fields(const std::string& vector_key, const std::string& unit,
                                       const std::string& meaning) {
    return {{"link", "", std::nullopt, "name of the link pushed"},
            {"point", "m", "[0, 0, 0]", "point of application"},
            {"point_frame", "", "link", "link | world: frame of point"},
            {vector_key, unit, std::nullopt, meaning},
            {vector_key + "_frame", "", "world", "link | world: frame of " + vector_key}};
  }
};

}  // namespace cartpole
