#include "src/model/mesh_uri.h"

#include <cctype>
#include <system_error>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPackagePathHint =
    "give the package's parent directory (the one holding NAME/) with --package-path or the scenario's "
    "package_paths";

bool is_file(const fs::path& path) {
  std::error_code ignored;  // unreadable or malformed counts as absent: the message lists the path
  return fs::is_regular_file(path, ignored);
}

std::string joined(const std::vector<fs::path>& paths) {
  std::string out;
  for (const fs::path& p : paths) out += (out.empty() ? "" : ", ") + p.string();
  return out;
}

// "a%20b" -> "a b"; a malformed escape is kept as written (the lookup then names it).
std::string percent_decoded(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 2 < text.size() && std::isxdigit(static_cast<unsigned char>(text[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(text[i + 2]))) {
      out += static_cast<char>(std::stoi(text.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

// A local path: absolute as is, relative against the URDF's directory; it must exist.
fs::path existing_local_path(const fs::path& path, const std::string& urdf_path, const std::string& context) {
  const fs::path candidate =
      (path.is_absolute() ? path : fs::path(urdf_path).parent_path() / path).lexically_normal();
  if (!is_file(candidate)) {
    throw Error(context + "no such file; tried " + candidate.string() +
                (path.is_absolute() ? "" : " (a relative path is relative to the URDF's directory)"));
  }
  return candidate;
}

fs::path resolve_package_uri(const std::string& rest, const std::vector<std::string>& package_paths,
                             const std::string& context) {
  const size_t slash = rest.find('/');
  const std::string name = rest.substr(0, slash);
  const std::string file = slash == std::string::npos ? "" : rest.substr(slash + 1);
  if (name.empty() || file.empty()) {
    throw Error(context + "expected package://NAME/path/to/mesh (a package name and a file inside it)");
  }
  std::string hint = kPackagePathHint;
  hint.replace(hint.find("NAME"), 4, name);
  if (package_paths.empty()) {
    throw Error(context + "package '" + name + "' cannot be found: no package paths given; " + hint);
  }
  std::vector<fs::path> tried;
  for (const std::string& entry : package_paths) {
    fs::path directory = fs::path(entry).lexically_normal();
    if (!directory.has_filename()) directory = directory.parent_path();  // "dir/" -> "dir"
    tried.push_back(directory / name / file);
    if (is_file(tried.back())) return tried.back();
    if (directory.filename() == name) {
      tried.push_back(directory / file);
      if (is_file(tried.back())) return tried.back();
    }
  }
  throw Error(context + "package '" + name + "' has no such file under the package paths; tried " + joined(tried) +
              "; " + hint);
}

}  // namespace

fs::path resolve_mesh_uri(const std::string& reference, const std::string& urdf_path,
                          const std::vector<std::string>& package_paths) {
  const std::string context = "mesh '" + reference + "' (in " + urdf_path + "): ";
  if (reference.empty()) throw Error(context + "empty filename");
  const size_t separator = reference.find("://");
  if (separator == std::string::npos) return existing_local_path(reference, urdf_path, context);

  const std::string scheme = reference.substr(0, separator);
  const std::string rest = reference.substr(separator + 3);
  if (scheme == "package") return resolve_package_uri(rest, package_paths, context);
  if (scheme == "file") {
    std::string path = percent_decoded(rest);
    if (path.starts_with("localhost/")) path.erase(0, std::string("localhost").size());
    if (path.empty()) throw Error(context + "file:// URI without a path");
    return existing_local_path(path, urdf_path, context);
  }
  throw Error(context + "unsupported URI scheme '" + scheme +
              "://': meshes are read from local files only, named by a path (relative to the URDF's "
              "directory, or absolute), file://PATH or package://NAME/PATH; copy the mesh to a local file and "
              "name that");
}

}  // namespace cartpole
