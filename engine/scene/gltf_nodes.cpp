// Node hierarchy with local and world transforms, and cameras. The JSON check guarantees one
// parent per node and no loops, so a walk from the roots visits each node once.
#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "scene/gltf_convert.h"

namespace specula::scene::detail {
namespace {

// glTF node matrices must be decomposable to TRS (no skew or projection), so translation is the last
// column, scale the column lengths (one negated for mirrors) and rotation what remains.
void decompose_trs(Node& node) {
  const glm::mat4& m = node.local;
  node.translation = glm::vec3(m[3]);
  glm::mat3 basis(m);
  node.scale = glm::vec3(glm::length(basis[0]), glm::length(basis[1]), glm::length(basis[2]));
  if (glm::determinant(basis) < 0.0f) node.scale.x = -node.scale.x;
  for (int axis = 0; axis < 3; ++axis)
    if (node.scale[axis] != 0.0f) basis[axis] /= node.scale[axis];
  node.rotation = glm::normalize(glm::quat_cast(basis));
}

Node node_of(const tinygltf::Node& n) {
  Node out;
  out.name = n.name;
  out.mesh = n.mesh;
  out.camera = n.camera;
  out.light = node_light(n);
  out.children = n.children;
  if (n.matrix.size() == 16) {
    double m[16];
    std::copy(n.matrix.begin(), n.matrix.end(), m);
    out.local = glm::mat4(glm::make_mat4(m));  // glTF matrices are column-major, as glm's
    out.has_matrix = true;
    decompose_trs(out);
    return out;
  }
  if (n.translation.size() == 3) out.translation = glm::vec3(float(n.translation[0]), float(n.translation[1]), float(n.translation[2]));
  if (n.rotation.size() == 4)  // glTF stores x, y, z, w; glm::quat takes w first
    out.rotation = glm::normalize(glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]), float(n.rotation[2])));
  if (n.scale.size() == 3) out.scale = glm::vec3(float(n.scale[0]), float(n.scale[1]), float(n.scale[2]));
  out.local = glm::translate(glm::mat4(1.0f), out.translation) * glm::mat4_cast(out.rotation) * glm::scale(glm::mat4(1.0f), out.scale);
  return out;
}

}  // namespace

void convert_nodes(const ConvertContext& context, ImportedScene& scene) {
  const auto& model = context.model;
  scene.nodes.clear();
  for (const auto& n : model.nodes) scene.nodes.push_back(node_of(n));
  for (std::size_t n = 0; n < scene.nodes.size(); ++n)
    for (int c : scene.nodes[n].children) scene.nodes[std::size_t(c)].parent = int(n);

  // Roots: the default scene's, else scene 0's, else every parentless node.
  const int scene_index = model.defaultScene >= 0 ? model.defaultScene : (model.scenes.empty() ? -1 : 0);
  if (scene_index >= 0) {
    scene.root_nodes = model.scenes[std::size_t(scene_index)].nodes;
  } else {
    for (std::size_t n = 0; n < scene.nodes.size(); ++n)
      if (scene.nodes[n].parent == kNoParent) scene.root_nodes.push_back(int(n));
  }
  // World transforms for every node, including those outside the chosen scene.
  std::vector<int> stack;
  for (std::size_t n = 0; n < scene.nodes.size(); ++n)
    if (scene.nodes[n].parent == kNoParent) stack.push_back(int(n));
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    auto& node = scene.nodes[std::size_t(n)];
    node.world = node.parent == kNoParent ? node.local : scene.nodes[std::size_t(node.parent)].world * node.local;
    for (int c : node.children) stack.push_back(c);
  }
}

std::vector<Camera> convert_cameras(const ConvertContext& context) {
  std::vector<Camera> cameras;
  for (const auto& c : context.model.cameras) {
    Camera out;
    out.name = c.name;
    if (c.type == "orthographic") {
      out.type = Camera::Type::Orthographic;
      out.xmag = float(c.orthographic.xmag);
      out.ymag = float(c.orthographic.ymag);
      out.znear = float(c.orthographic.znear);
      out.zfar = float(c.orthographic.zfar);
    } else {
      out.yfov = float(c.perspective.yfov);
      if (c.perspective.aspectRatio > 0) out.aspect_ratio = float(c.perspective.aspectRatio);
      out.znear = float(c.perspective.znear);
      if (c.perspective.zfar > 0) out.zfar = float(c.perspective.zfar);
    }
    cameras.push_back(out);
  }
  return cameras;
}

}  // namespace specula::scene::detail
