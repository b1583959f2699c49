#include "render/surface_pipelines.h"

#include <stdexcept>
#include <string>

namespace specula::render {

gpu::PrimitiveState face_culling_state(frame::FaceCulling culling, gpu::FrontFace pass_front) {
  const gpu::FrontFace reversed = pass_front == gpu::FrontFace::Ccw ? gpu::FrontFace::Cw : gpu::FrontFace::Ccw;
  return {.front_face = culling.mirrored ? reversed : pass_front,
          .cull_mode = culling.cull_back ? gpu::CullMode::Back : gpu::CullMode::None};
}

const gpu::RenderPipeline& SurfacePipelines::prepare(frame::FaceCulling culling, const ShaderVariant& variant) {
  const uint64_t k = key(culling, variant);
  if (auto it = pipelines_.find(k); it != pipelines_.end()) return it->second.pipeline;
  gpu::RenderPipeline pipeline = make_(face_culling_state(culling, pass_front_), specialization_constants(variant, culling));
  return pipelines_.emplace(k, Entry{{culling, variant}, std::move(pipeline)}).first->second.pipeline;
}

const gpu::RenderPipeline& SurfacePipelines::prepared(frame::FaceCulling culling, const ShaderVariant& variant) const {
  const auto it = pipelines_.find(key(culling, variant));
  if (it == pipelines_.end())
    throw std::logic_error("surface pipeline variant " + std::to_string(culling.index()) + "/" +
                           std::to_string(variant.key()) + " was not prepared");
  return it->second.pipeline;
}

std::vector<SurfacePipelines::Made> SurfacePipelines::made() const {
  std::vector<Made> out;
  for (const auto& [k, e] : pipelines_) out.push_back(e.made);
  return out;
}

}  // namespace specula::render
