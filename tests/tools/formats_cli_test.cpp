// `specula formats --json` must describe exactly what the device lets Device::create_texture do:
// every format it calls sampled can be created as a sampled texture, every format it calls
// unsupported is refused with UnsupportedFormat. On lavapipe, docs/lavapipe.md's measured facts hold:
// BC1-BC7 sample, ETC2 and ASTC are absent.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "gpu/gpu_test_fixture.h"
#include "gpu/vulkan_context.h"
#include "support/cli.h"

namespace specula::gpu::testing {
namespace {

class FormatsCliTest : public GpuTest {};

// The features line is what Vulkan itself says the physical device has (asked here directly).
TEST_F(FormatsCliTest, FeaturesAreWhatThePhysicalDeviceHas) {
  const auto run = test_support::run_specula({"formats", "--json"});
  ASSERT_EQ(run.exit_code, 0);
  const auto features = nlohmann::json::parse(run.out).at("features");
  VkPhysicalDeviceVulkan12Features v12{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceFeatures2 all{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &v12};
  vkGetPhysicalDeviceFeatures2(device.shared()->physical, &all);
  EXPECT_EQ(features.at("multi_draw_indirect").get<bool>(), bool(all.features.multiDrawIndirect));
  EXPECT_EQ(features.at("draw_indirect_first_instance").get<bool>(), bool(all.features.drawIndirectFirstInstance));
  EXPECT_EQ(features.at("descriptor_indexing").get<bool>(),
            bool(v12.descriptorIndexing && v12.runtimeDescriptorArray && v12.shaderSampledImageArrayNonUniformIndexing));
}

TEST_F(FormatsCliTest, TableMatchesWhatTheDeviceAccepts) {
  const auto run = test_support::run_specula({"formats", "--json"});
  ASSERT_EQ(run.exit_code, 0);
  const auto j = nlohmann::json::parse(run.out);
  EXPECT_EQ(j.at("adapter").get<std::string>(), adapter_.info().name);
  int checked = 0;
  for (const auto& row : j.at("formats")) {
    const auto format = parse_format(row.at("format").get<std::string>());
    ASSERT_TRUE(format) << row.dump();
    const FormatInfo& f = format_info(*format);
    const Extent3d size{f.block_width * 2, f.block_height * 2, 1};
    if (row.at("sampled").get<bool>()) {
      EXPECT_NO_THROW(device.create_texture({.label = f.name.data(), .size = size, .format = *format,
                                             .usage = TextureUsage::TextureBinding}))
          << f.name;
    } else if (!row.at("supported").get<bool>()) {
      try {
        device.create_texture({.label = f.name.data(), .size = size, .format = *format, .usage = TextureUsage::TextureBinding});
        ADD_FAILURE() << f.name << " was created although the table says unsupported";
      } catch (const Error& e) {
        EXPECT_EQ(e.kind(), ErrorKind::UnsupportedFormat) << e.what();
      }
    }
    ++checked;
  }
  EXPECT_GE(checked, 30);
}

TEST_F(FormatsCliTest, LavapipeSamplesBcButNotEtc2OrAstc) {
  if (adapter_.info().name.find("llvmpipe") == std::string::npos) GTEST_SKIP() << "lavapipe-specific facts";
  const auto j = nlohmann::json::parse(test_support::run_specula({"formats", "--json"}).out);
  std::map<std::string, nlohmann::json> rows;
  for (const auto& row : j.at("formats")) rows[row.at("format").get<std::string>()] = row;
  for (const char* bc : {"bc1-rgba-unorm", "bc2-rgba-unorm", "bc3-rgba-unorm", "bc4-r-unorm", "bc5-rg-unorm",
                         "bc6h-rgb-ufloat", "bc7-rgba-unorm"}) {
    ASSERT_TRUE(rows.count(bc)) << bc;
    EXPECT_TRUE(rows[bc].at("sampled").get<bool>()) << bc;
    EXPECT_TRUE(rows[bc].at("filterable").get<bool>()) << bc;
  }
  for (const char* absent : {"etc2-rgb8unorm", "astc-4x4-unorm"}) {
    ASSERT_TRUE(rows.count(absent)) << absent;  // compressed formats are listed even when absent
    EXPECT_FALSE(rows[absent].at("supported").get<bool>()) << absent;
  }
}

}  // namespace
}  // namespace specula::gpu::testing

namespace specula::gpu::testing {
namespace {

TEST(AdapterSelectionTest, SpeculaAdapterPicksByNameAndRejectsUnknownNames) {
  Instance instance;
  const std::vector<Adapter> adapters = instance.enumerate_adapters();
  ASSERT_FALSE(adapters.empty());
  const std::string name = adapters.back().info().name;
  const auto picked = test_support::run_specula({"formats", "--json"}, {"SPECULA_ADAPTER=" + name});
  ASSERT_EQ(picked.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(picked.out).at("adapter").get<std::string>(), name);
  const auto unknown = test_support::run_specula({"formats"}, {"SPECULA_ADAPTER=no-such-gpu"});
  EXPECT_EQ(unknown.exit_code, 1);
}

}  // namespace
}  // namespace specula::gpu::testing

namespace specula::gpu::testing {
namespace {

// What a bindless strategy needs (render/batching.h), asked of Vulkan directly.
std::vector<std::string> bindless_lacks_by_vulkan(VkPhysicalDevice physical) {
  VkPhysicalDeviceVulkan12Features v12{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceFeatures2 all{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &v12};
  vkGetPhysicalDeviceFeatures2(physical, &all);
  std::vector<std::string> lacks;
  if (!v12.descriptorIndexing) lacks.push_back("descriptorIndexing");
  if (!v12.runtimeDescriptorArray) lacks.push_back("runtimeDescriptorArray");
  if (!all.features.shaderSampledImageArrayDynamicIndexing) lacks.push_back("shaderSampledImageArrayDynamicIndexing");
  if (!v12.shaderSampledImageArrayNonUniformIndexing) lacks.push_back("shaderSampledImageArrayNonUniformIndexing");
  return lacks;
}

class BindlessCliTest : public GpuTest {};

TEST_F(BindlessCliTest, FormatsSaysWhichOfBindlessNeedsTheDeviceLacks) {
  const auto run = test_support::run_specula({"formats", "--json"});
  ASSERT_EQ(run.exit_code, 0);
  const auto bindless = nlohmann::json::parse(run.out).at("bindless");
  EXPECT_EQ(bindless.at("lacks").get<std::vector<std::string>>(), bindless_lacks_by_vulkan(device.shared()->physical));
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(device.shared()->physical, &props);
  EXPECT_EQ(bindless.at("max_per_stage_sampled_images").get<uint32_t>(), props.limits.maxPerStageDescriptorSampledImages);
  const auto text = test_support::run_specula({"formats"});
  for (const std::string& name : bindless_lacks_by_vulkan(device.shared()->physical))
    EXPECT_NE(text.out.find(name), std::string::npos) << name << "\n" << text.out;
}

// Bindless is not built: asking for it fails in one line naming what the device lacks, exit 1.
TEST_F(BindlessCliTest, BatchingBindlessFailsInOneLineNamingWhatTheDeviceLacks) {
  const std::vector<std::string> lacks = bindless_lacks_by_vulkan(device.shared()->physical);
  const std::string scene = (std::filesystem::path(SPECULA_SOURCE_DIR) / "scenes/gallery.json").string();
  const auto out = std::filesystem::path(SPECULA_BINARY_DIR) / "test-output" / "bindless.png";
  std::filesystem::remove(out);
  for (const auto& args : {std::vector<std::string>{"render", scene, "-o", out.string(), "--batching", "bindless"},
                           std::vector<std::string>{"profile", scene, "--frames", "1", "--batching", "bindless"}}) {
    const auto run = test_support::run_specula(args);
    EXPECT_EQ(run.exit_code, 1) << args[0] << ": " << run.output();
    EXPECT_EQ(run.output().find('\n'), run.output().size() - 1) << args[0] << ": " << run.output();
    EXPECT_NE(run.output().find("--batching bindless"), std::string::npos) << run.output();
    for (const std::string& name : lacks) EXPECT_NE(run.output().find(name), std::string::npos) << name << ": " << run.output();
    if (lacks.empty()) {
      EXPECT_NE(run.output().find("not built"), std::string::npos) << run.output();
    }
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace specula::gpu::testing
