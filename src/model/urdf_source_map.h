// A light pre-scan of a URDF's XML with tinyxml2. urdfdom reports no line numbers and reads some
// bad text silently (mass="abc" becomes 0), so this map keeps what it drops: each top-level
// <link>, <joint> and <material> with its line, and every sub-element below it (path such as
// "inertial/mass" or "visual/geometry/box") with its line and its attributes as written.
#pragma once

#include "cartpole/core/error.h"

#include <string>
#include <utility>
#include <vector>

namespace cartpole {

struct SourceElement {
  std::string path;  // relative to the owning entity, e.g. "inertial/mass"; "" for the entity itself
  int line = 0;
  std::vector<std::pair<std::string, std::string>> attributes;  // as written, in document order

  // The raw text of an attribute, or nullptr if absent.
  const std::string* attribute(const std::string& name) const;
};

// A top-level element of <robot>: a link, a joint or a material.
struct SourceEntity {
  std::string tag;   // "link", "joint" or "material"
  std::string name;  // its name attribute, "" if missing
  SourceElement element;               // the entity's own element (path "")
  std::vector<SourceElement> children;  // its sub-elements, depth-first in document order

  int line() const { return element.line; }
  // The first sub-element at this path, or nullptr.
  const SourceElement* find_child(const std::string& path) const;
};

class UrdfSourceMap {
 public:
  // Scans the XML text read from `path`. Throws cartpole::Error "path:line: ..." when the XML is
  // not well-formed or its root element is not <robot>.
  static UrdfSourceMap scan(const std::string& path, const std::string& xml_text);

  const std::string& path() const { return path_; }
  const std::string& robot_name() const { return robot_name_; }
  const std::vector<SourceEntity>& entities() const { return entities_; }

  // The first entity with this tag and name, or nullptr.
  const SourceEntity* find(const std::string& tag, const std::string& name) const;
  // Line of the entity's sub-element at `child_path`; falls back to the entity's own line, then 0.
  int line_of(const std::string& tag, const std::string& name,
              const std::string& child_path = "") const;
  // The place of an error: this file, `line` (0: unknown) and the element it is about ("joint
  // 'hinge'"; empty: the file as a whole).
  SourceLocation at(int line, std::string element = {}) const { return SourceLocation{path_, line, 0, std::move(element), ""}; }

 private:
  std::string path_;
  std::string robot_name_;
  std::vector<SourceEntity> entities_;
};

}  // namespace cartpole
