#include "viewer/viewer_app.h"

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>
#include <utility>

#include "core/error.h"
#include "core/image.h"
#include "gpu/gpu.h"
#include "profile/traced_probes.h"
#include "scene/scene_file_names.h"
#include "viewer/box_overlay.h"
#include "viewer/camera_controller.h"
#include "viewer/cube_faces.h"
#include "viewer/imgui_renderer.h"
#include "viewer/input_script.h"
#include "viewer/present_pass.h"
#include "viewer/probe_edits.h"
#include "viewer/probe_methods.h"
#include "viewer/scene_source.h"
#include "viewer/viewer_panel.h"
#include "viewer/window.h"

namespace specula::viewer {
namespace {

using Clock = std::chrono::steady_clock;

// The swapchain image's BGRA or RGBA bytes as an RGBA8 image, saved as they are (already sRGB).
void save_screenshot(const std::filesystem::path& path, std::span<const std::byte> bytes, gpu::TextureFormat format,
                     uint32_t width, uint32_t height) {
  std::vector<std::byte> rgba(bytes.begin(), bytes.end());
  if (format == gpu::TextureFormat::BGRA8Unorm || format == gpu::TextureFormat::BGRA8UnormSrgb)
    for (size_t i = 0; i + 3 < rgba.size(); i += 4) std::swap(rgba[i], rgba[i + 2]);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  save_image(path, image_from_rgba8(rgba.data(), int(width), int(height)), Encoding::Linear);
  std::fprintf(stderr, "view: screenshot %s (%ux%u)\n", path.string().c_str(), width, height);
}

// The options a budget is measured with: the viewer's first frame at its window's size, keyed by
// the adapter as `specula render` keys it, so the two share cached measurements.
profile::CalibrationOptions calibration_for(const ViewerOptions& o, const gpu::Adapter& adapter) {
  profile::CalibrationOptions c = o.calibration;
  c.adapter = adapter.info().name;
  c.frame = o.first_frame;
  c.width = o.width;
  c.height = o.height;
  return c;
}

class Viewer {
 public:
  explicit Viewer(const ViewerOptions& o)
      : options_(o), window_(fmt::format("specula view {}", o.scene.filename().string()), o.width, o.height),
        instance_({.label = "view", .extensions = window_.required_instance_extensions()}),
        adapter_(instance_.request_adapter()), device_queue_(adapter_.request_device({.label = "view", .swapchain = true})),
        surface_(std::make_shared<gpu::Surface>(instance_, [this](VkInstance i) { return window_.create_surface(i); })),
        source_(o.scene), methods_(calibration_for(o, adapter_)) {
    if (!o.input.empty()) events_ = load_input_script(o.input);
    uint32_t w = 0, h = 0;
    window_.framebuffer_size(w, h);
    swapchain_ = std::make_unique<gpu::Swapchain>(device(), surface_, gpu::SwapchainDescriptor{
        .label = "view", .width = w, .height = h, .present_mode = o.present_mode});
    view_ = source_.load(device(), queue());
    panel_.textures = view_->textures.settings;
    panel_.scene = o.scene.string();
    panel_.scene_frame = o.first_frame;
    show_panel_ = o.panel;
    // Orbit and fly start from the scene camera's pose, orbiting the scene's centre's distance ahead.
    const frame::FrameData first = view_->frames.frame({.frame = o.first_frame, .width = w, .height = h});
    file_probes_ = first.probes;
    methods_.update(device(), queue(), file_probes_, budget_scene());
    const frame::Aabb bounds = scene_bounds(first);
    camera_.reset(first.camera, glm::length(first.camera.position - 0.5f * (bounds.min + bounds.max)));
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
    present_ = std::make_unique<PresentPass>(device(), swapchain_->format());
    ui_ = std::make_unique<ImGuiRenderer>(device(), queue(), swapchain_->format());
  }
  ~Viewer() {
    device().poll(true);
    ui_.reset();
    ImGui::DestroyContext();
  }

  int run() {
    std::fprintf(stderr, "view: showing %s\n", source_.path().string().c_str());  // tests wait for it
    while (!window_.should_close() && !quit_) {
      if (options_.frames && loop_frame_ >= *options_.frames) break;
      window_.poll();
      for (int key : window_.take_keys()) on_key(key);
      while (next_event_ < events_.size() && events_[next_event_].frame <= loop_frame_) on_event(events_[next_event_++]);
      on_mouse(window_.take_mouse());
      if (source_.changed() || std::exchange(reload_textures_, false)) reload();
      const bool last = options_.frames && loop_frame_ + 1 == *options_.frames;
      const bool final_shot = last && !options_.screenshot.empty();
      draw_frame(final_shot ? options_.screenshot : std::exchange(pending_screenshot_, {}),
                 !final_shot && std::exchange(screenshot_overlays_, false));
      ++loop_frame_;
    }
    return 0;
  }

 private:
  const gpu::Device& device() const { return device_queue_.first; }
  gpu::Queue& queue() { return device_queue_.second; }

  // The file budgets are measured on; none for a glTF model's default scene.
  std::filesystem::path budget_scene() const { return is_gltf(source_.path()) ? std::filesystem::path() : source_.path(); }

  void reload() {
    try {
      std::unique_ptr<LoadedView> fresh = source_.load(device(), queue(), texture_override_);
      std::vector<frame::ProbeData> probes = fresh->frames.frame({.frame = panel_.scene_frame, .width = 16, .height = 16}).probes;
      try {
        methods_.update(device(), queue(), probes, budget_scene());  // the edits of probes that still exist
        panel_.probe_error.clear();
      } catch (const std::invalid_argument& e) {
        panel_.probe_error = e.what();  // the last good edits stay
      }
      device().poll(true);
      view_ = std::move(fresh);
      panel_.textures = view_->textures.settings;
      file_probes_ = std::move(probes);
      traced_ = std::make_unique<profile::TracedProbes>();
      refresh_views_ = true;
      panel_.error.clear();
      std::fprintf(stderr, "view: reloaded %s\n", source_.path().string().c_str());
    } catch (const InputError& e) {
      panel_.error = e.what();
      std::fprintf(stderr, "view: reload failed, keeping the last good scene: %s\n", e.what());
    }
  }

  void on_key(int key) {
    switch (key) {
      case GLFW_KEY_ESCAPE: quit_ = true; break;
      case GLFW_KEY_H: case GLFW_KEY_F1: help_ = !help_; break;
      case GLFW_KEY_TAB: show_panel_ = !show_panel_; break;
      case GLFW_KEY_F: fit_ = true; break;
      case GLFW_KEY_R: reload(); break;
      case GLFW_KEY_P: case GLFW_KEY_F12: pending_screenshot_ = fmt::format("specula-view-{:04d}.png", screenshots_++); break;
      case GLFW_KEY_SPACE: panel_.playing = !panel_.playing; break;
      case GLFW_KEY_PERIOD: if (!panel_.playing) ++panel_.scene_frame; break;
      case GLFW_KEY_C:
        camera_.set_mode(CameraMode((int(camera_.mode()) + 1) % 3));
        break;
      case GLFW_KEY_W: camera_.move({0, 0, step()}); break;
      case GLFW_KEY_S: camera_.move({0, 0, -step()}); break;
      case GLFW_KEY_A: camera_.move({-step(), 0, 0}); break;
      case GLFW_KEY_D: camera_.move({step(), 0, 0}); break;
      case GLFW_KEY_Q: camera_.move({0, -step(), 0}); break;
      case GLFW_KEY_E: camera_.move({0, step(), 0}); break;
      default: break;
    }
  }
  float step() const { return camera_.mode() == CameraMode::Orbit ? 0.05f : 0.05f * camera_.distance(); }

  void take_camera() {
    if (camera_.mode() == CameraMode::Scene) camera_.set_mode(CameraMode::Orbit);
  }

  void on_event(const InputEvent& e) {
    const auto fail = [&](const std::string& what) { throw InputError(e.where, what); };
    static const std::pair<const char*, int> kKeys[] = {
        {"H", GLFW_KEY_H}, {"F1", GLFW_KEY_F1}, {"Tab", GLFW_KEY_TAB}, {"F", GLFW_KEY_F}, {"C", GLFW_KEY_C},
        {"R", GLFW_KEY_R}, {"P", GLFW_KEY_P}, {"F12", GLFW_KEY_F12}, {"Space", GLFW_KEY_SPACE},
        {"Period", GLFW_KEY_PERIOD}, {"W", GLFW_KEY_W}, {"A", GLFW_KEY_A}, {"S", GLFW_KEY_S}, {"D", GLFW_KEY_D},
        {"Q", GLFW_KEY_Q}, {"E", GLFW_KEY_E}, {"Escape", GLFW_KEY_ESCAPE}};
    if (e.verb == "key") {
      for (const auto& [name, code] : kKeys)
        if (e.words[0] == name) return on_key(code);
      fail(fmt::format("unknown key '{}'", e.words[0]));
    } else if (e.verb == "orbit") {
      take_camera();
      camera_.rotate(e.numbers[0], e.numbers[1]);
    } else if (e.verb == "move") {
      take_camera();
      camera_.move({e.numbers[0], e.numbers[1], e.numbers[2]});
    } else if (e.verb == "zoom") {
      take_camera();
      camera_.zoom(e.numbers[0]);
    } else if (e.verb == "mode") {
      for (CameraMode m : {CameraMode::Scene, CameraMode::Orbit, CameraMode::Fly})
        if (e.words[0] == camera_mode_name(m)) return camera_.set_mode(m);
      fail(fmt::format("unknown camera mode '{}' (scene, orbit, fly)", e.words[0]));
    } else if (e.verb == "resize") {
      if (e.numbers[0] < 1 || e.numbers[1] < 1 || e.numbers[0] > 8192 || e.numbers[1] > 8192) fail("size out of 1..8192");
      window_.set_size(uint32_t(e.numbers[0]), uint32_t(e.numbers[1]));
    } else if (e.verb == "minimise") {
      window_.iconify();
      minimised_ = true;  // without a window manager (Xvfb) iconify has no effect: say so ourselves
    } else if (e.verb == "restore") {
      window_.restore();
      minimised_ = false;
    } else if (e.verb == "panel") {
      if (e.words[0] != "show" && e.words[0] != "hide") fail("panel takes show or hide");
      show_panel_ = e.words[0] == "show";
    } else if (e.verb == "probe") {
      panel_.probe = probe_index(e);
      panel_.show_map = true;
      refresh_views_ = true;
    } else if (e.verb == "probe-set") {
      const int index = probe_index(e);
      if (!is_probe_edit_key(e.words[0])) throw InputError(e.arg_where[1], unknown_key_message(e.words[0]));
      if (const std::string error = set_probe(index, e.words[0], e.words[1]); !error.empty()) throw InputError(e.arg_where[2], error);
    } else if (e.verb == "boxes" || e.verb == "faces") {
      if (e.words[0] != "show" && e.words[0] != "hide") fail(e.verb + " takes show or hide");
      (e.verb == "boxes" ? panel_.show_boxes : panel_.show_faces) = e.words[0] == "show";
      refresh_views_ = true;
    } else if (e.verb == "save-faces") {
      save_faces(e.words[0], e.where);
    } else if (e.verb == "batching") {
      try {
        panel_.batching = render::parse_batching(e.words[0]);
      } catch (const std::invalid_argument&) {
        fail("batching takes none, sorted or atlas");
      }
    } else if (e.verb == "compression") {
      const auto c = scene::value_named<scene::TextureCompression>(scene::kTextureCompressionNames, e.words[0]);
      if (!c) throw InputError(e.arg_where[0], "compression takes none, auto, bc1, bc3, bc4, bc5 or bc7");
      set_compression(*c);
    } else if (e.verb == "screenshot") {
      pending_screenshot_ = e.words[0];
      screenshot_overlays_ = true;  // the window as shown: how docs/commands/view.md's picture is made
    }
  }

  // The probe an event's first argument names; an InputError at that argument when the scene has
  // no such probe. The range is checked on the float: converting one beyond int's range is undefined.
  int probe_index(const InputEvent& e) const {
    const float n = e.numbers[0];
    const bool in_range = n >= 0.0f && n < float(file_probes_.size());
    const int index = in_range ? int(n) : -1;
    if (!in_range || n != float(index))
      throw InputError(e.arg_where[0], fmt::format("no probe {} (the scene has {})", n, file_probes_.size()));
    return index;
  }

  // Another texture compression (the scene file's budget and quality kept): the textures are
  // prepared again by a fresh load, from the texture cache where they were encoded before.
  void set_compression(scene::TextureCompression compression) {
    scene::TextureSettings settings = view_->textures.settings;
    settings.compression = compression;
    texture_override_ = settings;
    reload_textures_ = true;
  }

  // Sets KEY of probe INDEX as `probe-set` writes it and chooses its method again. Returns why the
  // edit was refused (it is undone then), or nothing.
  std::string set_probe(int index, const std::string& key, const std::string& value) {
    const std::string& name = file_probes_[size_t(index)].name;
    const ProbeEdit before = methods_.edit(name);
    try {
      set_probe_field(methods_.edit(name), key, value);
      methods_.update(device(), queue(), file_probes_, budget_scene());
    } catch (const std::invalid_argument& e) {
      methods_.edit(name) = before;
      return e.what();
    } catch (const InputError& e) {
      methods_.edit(name) = before;
      return e.what();
    }
    refresh_views_ = true;
    return {};
  }

  // The selected probe as last drawn, read back; empty before it was drawn.
  std::optional<envmap::EnvMap> read_selected_probe() const {
    if (panel_.probe < 0 || size_t(panel_.probe) >= file_probes_.size()) return std::nullopt;
    std::optional<envmap::EnvMap> map = view_->renderer.read_probe(file_probes_[size_t(panel_.probe)].name);
    if (map && map->layers.empty()) return std::nullopt;
    return map;
  }

  // The cube faces view of the selected probe, as the panel shows it, saved as a PNG.
  void save_faces(const std::filesystem::path& path, const std::string& where) {
    const std::optional<envmap::EnvMap> map = read_selected_probe();
    if (!map) throw InputError(where, fmt::format("probe {} has not been drawn yet", panel_.probe));
    const Image strip = cube_faces_strip(*map);
    const std::vector<std::byte> bytes = srgb_bytes(strip);
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    save_image(path, image_from_rgba8(bytes.data(), strip.width, strip.height), Encoding::Linear);
    std::fprintf(stderr, "view: cube faces %s (%dx%d)\n", path.string().c_str(), strip.width, strip.height);
  }

  void on_mouse(const MouseInput& m) {
    if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse && show_panel_) return;
    if (m.left && (m.dx || m.dy)) {
      take_camera();
      camera_.rotate(float(-m.dx) * 0.005f, float(-m.dy) * 0.005f);
    }
    if (m.right && (m.dx || m.dy) && camera_.mode() == CameraMode::Orbit) camera_.move({float(-m.dx) * 0.002f, float(m.dy) * 0.002f, 0});
    if (m.scroll != 0) {
      take_camera();
      camera_.zoom(m.scroll > 0 ? 0.9f : 1.1f);
    }
  }

  // A screenshot hides the panel and overlays unless `with_overlays` (the scripted verb).
  void draw_frame(const std::filesystem::path& screenshot, bool with_overlays) {
    uint32_t w = 0, h = 0;
    window_.framebuffer_size(w, h);
    if (minimised_ || window_.iconified() || w == 0 || h == 0) {
      if (swapchain_->size().width) swapchain_->configure(0, 0);  // nothing to present to
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      return;
    }
    if (swapchain_->size().width != w || swapchain_->size().height != h) swapchain_->configure(w, h);
    std::optional<gpu::Texture> image = swapchain_->acquire();
    if (!image) {
      swapchain_->configure(w, h);
      return;
    }
    const uint32_t sw = image->width(), sh = image->height();
    const auto start = Clock::now();
    frame::FrameData frame = view_->frames.frame({.frame = panel_.scene_frame, .width = sw, .height = sh});
    frame::apply_probe_overrides(frame, methods_.overrides());  // the panel's edits and budgets' choices
    if (fit_) {
      camera_.frame_to_fit(scene_bounds(frame), frame.camera.lens, frame.camera.aspect);
      fit_ = false;
    }
    camera_.apply(frame.camera);
    render::RenderOptions render_options{.msaa = options_.msaa, .read_back = false, .label = source_.path().string()};
    render::apply_batching(panel_.batching, render_options);
    render_options.probe_texels = traced_.get();  // "render": "traced" probes, as `specula render` traces them
    const render::RenderedFrame rendered = view_->renderer.render(frame, render_options);

    gpu::CommandEncoder encoder = device().create_command_encoder({.label = "view present"});
    const gpu::TextureView target = image->create_view();
    present_->draw(encoder, view_->renderer.color_target(), target);
    const bool overlays =
        (screenshot.empty() || with_overlays) && (show_panel_ || help_ || panel_.show_boxes || !panel_.error.empty());
    const double cpu_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    counters_ = count_frame(rendered, cpu_ms);
    history_.push(counters_);
    if (overlays) draw_overlays(encoder, target, frame, rendered, sw, sh);
    gpu::Buffer readback;
    if (!screenshot.empty()) {
      readback = device().create_buffer({.label = "screenshot", .size = uint64_t(sw) * sh * 4,
                                         .usage = gpu::BufferUsage::MapRead | gpu::BufferUsage::CopyDst});
      encoder.copy_texture_to_buffer({.texture = *image}, {.buffer = readback}, {sw, sh, 1});
    }
    encoder.prepare_for_present(*image);
    if (!swapchain_->present(queue(), encoder.finish())) swapchain_->configure(w, h);
    if (readback) save_screenshot(screenshot, readback.map_read(), swapchain_->format(), sw, sh);
    if (panel_.playing) ++panel_.scene_frame;
  }

  void draw_overlays(gpu::CommandEncoder& encoder, const gpu::TextureView& target, const frame::FrameData& frame,
                     const render::RenderedFrame& rendered, uint32_t w, uint32_t h) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(w), float(h));
    io.DeltaTime = 1.0f / 60.0f;
    double mx = 0, my = 0;
    glfwGetCursorPos(window_.handle(), &mx, &my);
    io.MousePos = ImVec2(float(mx), float(my));
    io.MouseDown[0] = glfwGetMouseButton(window_.handle(), GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    panel_.camera = camera_.mode();
    panel_.present_mode = gpu::present_mode_name(swapchain_->present_mode());
    ImGui::NewFrame();
    if (panel_.show_boxes) draw_probe_boxes(*ImGui::GetBackgroundDrawList(), frame, panel_.probe);
    if (show_panel_) {
      if (refresh_views_ && (panel_.show_map || panel_.show_faces)) update_probe_views();
      const PanelActions actions = draw_panel(panel_, frame, rendered, counters_, history_, methods_,
                                              {.map = probe_map_id_, .faces = probe_faces_id_});
      refresh_views_ = refresh_views_ || actions.refresh_views;
      if (actions.edit) panel_.probe_error = set_probe(panel_.probe, actions.edit->first, actions.edit->second);
      if (actions.compression) set_compression(*actions.compression);
    }
    if (help_) draw_help();
    if (!panel_.error.empty()) draw_error(panel_.error);
    ImGui::Render();
    ui_->draw(encoder, target, ImGui::GetDrawData());
  }

  // The selected probe's map and cube faces, read back for the panel.
  void update_probe_views() {
    refresh_views_ = false;
    probe_map_id_ = probe_faces_id_ = nullptr;
    ui_->clear_textures();
    const std::optional<envmap::EnvMap> map = read_selected_probe();
    if (!map) return;
    const auto upload = [&](const Image& image, gpu::Texture& texture, const char* label) {
      texture = device().create_texture({.label = label, .size = {uint32_t(image.width), uint32_t(image.height)},
                                         .format = gpu::TextureFormat::RGBA8Unorm,
                                         .usage = gpu::TextureUsage::TextureBinding | gpu::TextureUsage::CopyDst});
      queue().write_texture({.texture = texture}, srgb_bytes(image), {}, {uint32_t(image.width), uint32_t(image.height), 1});
      return ui_->add_texture(texture.create_view());
    };
    if (panel_.show_map) probe_map_id_ = upload(map->layers[0], probe_map_, "probe map view");
    if (panel_.show_faces) probe_faces_id_ = upload(cube_faces_strip(*map), probe_faces_, "probe faces view");
  }

  ViewerOptions options_;
  Window window_;
  gpu::Instance instance_;
  gpu::Adapter adapter_;
  std::pair<gpu::Device, gpu::Queue> device_queue_;
  std::shared_ptr<gpu::Surface> surface_;
  std::unique_ptr<gpu::Swapchain> swapchain_;
  SceneSource source_;
  ProbeMethods methods_;
  std::unique_ptr<LoadedView> view_;
  // The panel's texture compression, replacing the scene file's from the next load on (a reload
  // keeps it); empty: as the file says.
  std::optional<scene::TextureSettings> texture_override_;
  std::vector<frame::ProbeData> file_probes_;  // the probes as the file says, for the edits
  std::unique_ptr<profile::TracedProbes> traced_ = std::make_unique<profile::TracedProbes>();
  std::unique_ptr<PresentPass> present_;
  std::unique_ptr<ImGuiRenderer> ui_;
  std::vector<InputEvent> events_;
  size_t next_event_ = 0;
  uint64_t loop_frame_ = 0;
  CameraController camera_;
  PanelState panel_;
  FrameCounters counters_;
  CounterHistory history_;
  bool show_panel_ = true, help_ = false, fit_ = false, quit_ = false, minimised_ = false, refresh_views_ = false;
  bool reload_textures_ = false;  // the texture compression changed: load the scene again before the next frame
  bool screenshot_overlays_ = false;
  std::filesystem::path pending_screenshot_;
  int screenshots_ = 0;
  gpu::Texture probe_map_, probe_faces_;
  ImTextureID probe_map_id_ = nullptr, probe_faces_id_ = nullptr;
};

}  // namespace

int run_viewer(const ViewerOptions& options) {
  Viewer viewer(options);
  return viewer.run();
}

}  // namespace specula::viewer
