#include "src/model/urdf_source_map.h"

#include <tinyxml2.h>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

SourceElement record_element(const tinyxml2::XMLElement& xml, const std::string& path) {
  SourceElement element;
  element.path = path;
  element.line = xml.GetLineNum();
  for (const tinyxml2::XMLAttribute* a = xml.FirstAttribute(); a != nullptr; a = a->Next()) {
    element.attributes.emplace_back(a->Name(), a->Value());
  }
  return element;
}

void record_children(const tinyxml2::XMLElement& parent, const std::string& parent_path,
                     std::vector<SourceElement>& out) {
  for (const tinyxml2::XMLElement* child = parent.FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    const std::string path =
        parent_path.empty() ? std::string(child->Name()) : parent_path + "/" + child->Name();
    out.push_back(record_element(*child, path));
    record_children(*child, path, out);
  }
}

}  // namespace

const std::string* SourceElement::attribute(const std::string& name) const {
  for (const auto& [key, value] : attributes) {
    if (key == name) return &value;
  }
  return nullptr;
}

const SourceElement* SourceEntity::find_child(const std::string& path) const {
  for (const SourceElement& child : children) {
    if (child.path == path) return &child;
  }
  return nullptr;
}

UrdfSourceMap UrdfSourceMap::scan(const std::string& path, const std::string& xml_text) {
  UrdfSourceMap map;
  map.path_ = path;
  tinyxml2::XMLDocument document;
  if (document.Parse(xml_text.data(), xml_text.size()) != tinyxml2::XML_SUCCESS) {
    throw Error(map.at(document.ErrorLineNum()), std::string("malformed XML: ") + document.ErrorStr());
  }
  const tinyxml2::XMLElement* robot = document.RootElement();
  if (robot == nullptr || std::string(robot->Name()) != "robot") {
    throw Error(map.at(robot ? robot->GetLineNum() : 0),
                "expected the root element <robot>, found " +
                (robot ? "<" + std::string(robot->Name()) + ">" : std::string("no element")));
  }
  if (const char* name = robot->Attribute("name")) map.robot_name_ = name;
  for (const tinyxml2::XMLElement* xml = robot->FirstChildElement(); xml != nullptr;
       xml = xml->NextSiblingElement()) {
    const std::string tag = xml->Name();
    if (tag != "link" && tag != "joint" && tag != "material") continue;
    SourceEntity entity;
    entity.tag = tag;
    if (const char* name = xml->Attribute("name")) entity.name = name;
    entity.element = record_element(*xml, "");
    record_children(*xml, "", entity.children);
    map.entities_.push_back(std::move(entity));
  }
  return map;
}

const SourceEntity* UrdfSourceMap::find(const std::string& tag, const std::string& name) const {
  for (const SourceEntity& entity : entities_) {
    if (entity.tag == tag && entity.name == name) return &entity;
  }
  return nullptr;
}

int UrdfSourceMap::line_of(const std::string& tag, const std::string& name,
                           const std::string& child_path) const {
  const SourceEntity* entity = find(tag, name);
  if (entity == nullptr) return 0;
  if (!child_path.empty()) {
    if (const SourceElement* child = entity->find_child(child_path)) return child->line;
  }
  return entity->line();
}

}  // namespace cartpole
