// Persistent pipeline cache: the file format rejects every damaged or mismatched file, and a
// pipeline built over a damaged file notes it, compiles cold and leaves a good file behind.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "gpu_types.h"
#include "shader_sources.h"
#include "test_support.h"
#include "scene/errors.h"
#include "vulkan/cache_file_io.h"
#include "vulkan/compute_pipeline.h"
#include "vulkan/kernel_specialization.h"
#include "vulkan/pipeline_cache.h"

namespace eclair {
namespace {

namespace fs = std::filesystem;

PipelineCacheIdentity someIdentity() {
    PipelineCacheIdentity id{.vendorId = 0x10de, .deviceId = 0x2330, .driverVersion = 555, .pipelineKey = 42};
    for (std::size_t i = 0; i < id.cacheUuid.size(); ++i) id.cacheUuid[i] = static_cast<std::uint8_t>(i * 7);
    return id;
}

TEST(PipelineCacheFile, RoundTripsTheDriverData) {
    const std::vector<std::uint8_t> data{1, 2, 3, 250, 0, 9};
    const PipelineCacheFileContents back = decodePipelineCacheFile(encodePipelineCacheFile(someIdentity(), data),
                                                                   someIdentity());
    EXPECT_EQ(back.problem, "");
    EXPECT_EQ(back.data, data);
}

TEST(PipelineCacheFile, RejectsTruncatedCorruptAndMismatchedFiles) {
    const std::vector<std::uint8_t> data(100, 7);
    const std::vector<std::uint8_t> good = encodePipelineCacheFile(someIdentity(), data);
    auto problemOf = [](std::vector<std::uint8_t> file, const PipelineCacheIdentity& id) {
        const PipelineCacheFileContents c = decodePipelineCacheFile(file, id);
        EXPECT_TRUE(c.data.empty());
        return c.problem;
    };
    EXPECT_NE(problemOf({good.begin(), good.begin() + 63}, someIdentity()).find("shorter than its header"),
              std::string::npos);
    EXPECT_NE(problemOf({good.begin(), good.end() - 1}, someIdentity()).find("truncated"), std::string::npos);
    std::vector<std::uint8_t> flipped = good;
    flipped[64 + 50] ^= 1;
    EXPECT_NE(problemOf(flipped, someIdentity()).find("checksum"), std::string::npos);
    std::vector<std::uint8_t> magic = good;
    magic[0] = 'X';
    EXPECT_NE(problemOf(magic, someIdentity()).find("not an Eclair"), std::string::npos);
    PipelineCacheIdentity otherDriver = someIdentity();
    otherDriver.driverVersion += 1;
    EXPECT_NE(problemOf(good, otherDriver).find("another device or driver"), std::string::npos);
    PipelineCacheIdentity otherUuid = someIdentity();
    otherUuid.cacheUuid[15] ^= 1;
    EXPECT_NE(problemOf(good, otherUuid).find("another device or driver"), std::string::npos);
    PipelineCacheIdentity otherPipeline = someIdentity();
    otherPipeline.pipelineKey += 1;
    EXPECT_NE(problemOf(good, otherPipeline).find("another pipeline"), std::string::npos);
}

TEST(PipelineCacheFile, KeyChangesWithSpirvSpecializationAndLayout) {
    const std::vector<std::uint32_t> spirv{0x07230203, 1, 2, 3};
    const std::vector<std::uint32_t> spec{1, 0, 8};
    const std::uint64_t key = pipelineKeyOf(spirv, spec, 4, 16);
    std::vector<std::uint32_t> otherSpirv = spirv;
    otherSpirv[3] = 4;
    std::vector<std::uint32_t> otherSpec = spec;
    otherSpec[2] = 16;
    EXPECT_NE(pipelineKeyOf(otherSpirv, spec, 4, 16), key);
    EXPECT_NE(pipelineKeyOf(spirv, otherSpec, 4, 16), key);
    EXPECT_NE(pipelineKeyOf(spirv, spec, 5, 16), key);
    EXPECT_NE(pipelineKeyOf(spirv, spec, 4, 32), key);
    EXPECT_EQ(pipelineKeyOf(spirv, spec, 4, 16), key);
}

// Restores one environment variable when the test ends.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        value ? ::setenv(name, value, 1) : ::unsetenv(name);
    }
    ~ScopedEnv() { old_ ? ::setenv(name_, old_->c_str(), 1) : ::unsetenv(name_); }

private:
    const char* name_;
    std::optional<std::string> old_;
};

TEST(PipelineCacheFile, FolderFollowsXdgAndIsOffWithTheSwitch) {
    ScopedEnv dir("ECLAIR_PIPELINE_CACHE_DIR", nullptr);
    ScopedEnv xdg("XDG_CACHE_HOME", "/tmp/xdg-cache");
    ScopedEnv on("ECLAIR_PIPELINE_CACHE", nullptr);
    EXPECT_EQ(pipelineCacheDirectory(), "/tmp/xdg-cache/eclair");
    {
        ScopedEnv relative("XDG_CACHE_HOME", "relative");  // not absolute: ignored, as XDG says
        ScopedEnv home("HOME", "/home/someone");
        EXPECT_EQ(pipelineCacheDirectory(), "/home/someone/.cache/eclair");
    }
    ScopedEnv off("ECLAIR_PIPELINE_CACHE", "0");
    EXPECT_EQ(pipelineCacheDirectory(), "");
}

// A fresh folder under the build's temporary directory, removed at the end.
class CacheFolder {
public:
    CacheFolder() {
        path_ = fs::temp_directory_path() /
                ("eclair-pipeline-cache-" + std::to_string(::getpid()) + "-" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(path_);
    }
    ~CacheFolder() { fs::remove_all(path_); }
    std::string path() const { return path_.string(); }

private:
    fs::path path_;
};

// The small adaptive_args pipeline, through a cache file in `folder`.
std::unique_ptr<ComputePipeline> argsPipeline(const VulkanContext& context, const std::string& folder,
                                              SpecializationValues& values) {
    const Scene scene = test::sceneFromJson(R"({"camera": {"from": [0, 0, -5], "at": [0, 0, 0], "fov": 40},
      "image": {"width": 8, "height": 8}, "materials": {"m": {"diffuse": [1, 1, 1]}},
      "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]})");
    values = pipelineSpecializations(scene, GpuRenderOptions{}, context.info()).lists;
    static const std::vector<VkDescriptorType> bindings = kernelBindings(true);
    return std::make_unique<ComputePipeline>(
        context, ComputePipelineDesc{.spirv = adaptiveArgsShaderSpirv(),
                                     .bindings = bindings,
                                     .pushConstantBytes = sizeof(gpu::TilePush),
                                     .specialization = values,
                                     .pipelineCacheDirectory = folder});
}

std::string onlyFileIn(const std::string& folder) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(folder)) files.push_back(e.path());
    EXPECT_EQ(files.size(), 1u) << "one cache file and no temporary files left in " << folder;
    return files.empty() ? "" : files[0].string();
}

// A file of `bytes` bytes in `folder`, last used `age` ago.
void writeAged(const std::string& folder, const std::string& name, std::size_t bytes, std::chrono::seconds age) {
    fs::create_directories(folder);
    const fs::path path = fs::path(folder) / name;
    std::ofstream(path, std::ios::binary) << std::string(bytes, 'x');
    fs::last_write_time(path, fs::file_time_type::clock::now() - age);
}

TEST(CacheFolder, SizesAreBytesOrKMG) {
    EXPECT_EQ(parseCacheSize("4096"), 4096u);
    EXPECT_EQ(parseCacheSize("64K"), 64u << 10);
    EXPECT_EQ(parseCacheSize("512m"), std::uint64_t(512) << 20);
    EXPECT_EQ(parseCacheSize("2G"), std::uint64_t(2) << 30);
    EXPECT_EQ(parseCacheSize("0"), 0u);
    for (const char* bad : {"", "M", "12MB", "1.5G", "-1", " 1", "99999999999999999999", "17179869184G"}) {
        EXPECT_EQ(parseCacheSize(bad), std::nullopt) << bad;
    }
    ScopedEnv unset("ECLAIR_PIPELINE_CACHE_MAX_SIZE", nullptr);
    EXPECT_EQ(cacheFolderLimit(), kDefaultCacheFolderBytes);
    ScopedEnv bad("ECLAIR_PIPELINE_CACHE_MAX_SIZE", "lots");
    try {
        cacheFolderLimit();
        ADD_FAILURE() << "a malformed limit is refused";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("ECLAIR_PIPELINE_CACHE_MAX_SIZE=lots: not a size"), std::string::npos) << e.what();
    }
}

// The folder is trimmed to its limit least recently used first; a read counts as a use; files
// that are not the cache's are left; a temporary file an hour old is removed, a newer one kept.
TEST(CacheFolder, TrimsTheLeastRecentlyUsedFilesToItsLimit) {
    const CacheFolder folder;
    for (int i = 0; i < 10; ++i) {
        writeAged(folder.path(), "spirv-" + std::to_string(i) + ".bin", 1000, std::chrono::seconds(100 - i));  // 0 oldest
    }
    writeAged(folder.path(), "notes.txt", 50000, std::chrono::seconds(1000));
    writeAged(folder.path(), "pipeline-a.bin.Ab12Cd", 1000, std::chrono::hours(2));
    writeAged(folder.path(), "pipeline-b.bin.Ef34Gh", 1000, std::chrono::seconds(10));
    std::vector<std::uint8_t> bytes;
    std::string problem;
    ASSERT_TRUE(readCacheFile(folder.path() + "/spirv-1.bin", bytes, problem));  // now the newest
    trimCacheFolder(folder.path(), 6500);
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(folder.path())) left.push_back(e.path().filename().string());
    std::sort(left.begin(), left.end());
    EXPECT_EQ(left, (std::vector<std::string>{"notes.txt", "pipeline-b.bin.Ef34Gh", "spirv-1.bin", "spirv-5.bin", "spirv-6.bin",
                                              "spirv-7.bin", "spirv-8.bin", "spirv-9.bin"}));
    trimCacheFolder(folder.path(), 0);
    left.clear();
    for (const auto& e : fs::directory_iterator(folder.path())) left.push_back(e.path().filename().string());
    std::sort(left.begin(), left.end());
    EXPECT_EQ(left, (std::vector<std::string>{"notes.txt", "pipeline-b.bin.Ef34Gh"}));
}

// Writing a file trims the folder to ECLAIR_PIPELINE_CACHE_MAX_SIZE, keeping the file just written.
TEST(CacheFolder, AWriteKeepsTheFolderWithinTheLimit) {
    const CacheFolder folder;
    for (int i = 0; i < 8; ++i) writeAged(folder.path(), "pipeline-" + std::to_string(i) + ".bin", 1000, std::chrono::seconds(50 - i));
    ScopedEnv limit("ECLAIR_PIPELINE_CACHE_MAX_SIZE", "4K");
    EXPECT_EQ(replaceCacheFile(folder.path() + "/spirv-new.bin", std::vector<std::uint8_t>(1000, 7)), "");
    std::uint64_t total = 0;
    bool kept = false;
    for (const auto& e : fs::directory_iterator(folder.path())) {
        total += e.file_size();
        kept = kept || e.path().filename() == "spirv-new.bin";
    }
    EXPECT_LE(total, 4096u);
    EXPECT_GE(total, 4000u) << "only as many files as needed are removed";
    EXPECT_TRUE(kept);
}

TEST(PersistentPipelineCache, SecondBuildIsWarmFromTheFileTheFirstWrote) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const VulkanContext& context = *test::vulkanContext();
    CacheFolder folder;
    SpecializationValues values;
    const auto cold = argsPipeline(context, folder.path(), values);
    EXPECT_FALSE(cold->warmCache());
    EXPECT_TRUE(cold->notes().empty());
    const std::string file = onlyFileIn(folder.path());
    const auto warm = argsPipeline(context, folder.path(), values);
    EXPECT_TRUE(warm->warmCache());
    EXPECT_TRUE(warm->notes().empty());
    const auto none = argsPipeline(context, "", values);  // no folder: nothing read or written
    EXPECT_FALSE(none->warmCache());
    EXPECT_EQ(onlyFileIn(folder.path()), file);
}

TEST(PersistentPipelineCache, DamagedOrMismatchedFileIsNotedIgnoredAndReplaced) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const VulkanContext& context = *test::vulkanContext();
    CacheFolder folder;
    SpecializationValues values;
    argsPipeline(context, folder.path(), values);
    const std::string file = onlyFileIn(folder.path());
    std::vector<std::uint8_t> good(fs::file_size(file));
    std::ifstream(file, std::ios::binary).read(reinterpret_cast<char*>(good.data()), std::streamsize(good.size()));

    PipelineCacheIdentity otherDriver = pipelineCacheIdentity(context, 0);
    std::memcpy(&otherDriver.pipelineKey, good.data() + offsetof(PipelineCacheFileHeader, pipelineKey), 8);
    otherDriver.driverVersion += 1;
    const std::vector<std::uint8_t> payload(good.begin() + 64, good.end());
    struct Damage {
        const char* what;
        std::vector<std::uint8_t> bytes;
        const char* note;
    };
    std::vector<std::uint8_t> flipped = good;
    flipped.back() ^= 0x55;
    const std::vector<Damage> damages{
        {"empty", {}, "shorter than its header"},
        {"truncated", {good.begin(), good.end() - 1}, "truncated"},
        {"cut in its header", {good.begin(), good.begin() + 40}, "shorter than its header"},
        {"flipped byte", flipped, "checksum"},
        {"random bytes", std::vector<std::uint8_t>(4096, 0xA5), "not an Eclair"},
        {"other driver", encodePipelineCacheFile(otherDriver, payload), "another device or driver"},
    };
    for (const Damage& d : damages) {
        std::ofstream(file, std::ios::binary | std::ios::trunc)
            .write(reinterpret_cast<const char*>(d.bytes.data()), std::streamsize(d.bytes.size()));
        const auto p = argsPipeline(context, folder.path(), values);
        EXPECT_FALSE(p->warmCache()) << d.what;
        ASSERT_EQ(p->notes().size(), 1u) << d.what;
        EXPECT_NE(p->notes()[0].find(file), std::string::npos) << p->notes()[0];
        EXPECT_NE(p->notes()[0].find(d.note), std::string::npos) << d.what << ": " << p->notes()[0];
        const auto again = argsPipeline(context, folder.path(), values);  // the file was replaced
        EXPECT_TRUE(again->warmCache()) << d.what;
        EXPECT_TRUE(again->notes().empty()) << d.what;
    }
}

TEST(PersistentPipelineCache, ConcurrentColdBuildsLeaveOneWholeFile) {
    ECLAIR_REQUIRE_VULKAN_OR_SKIP();
    const VulkanContext& context = *test::vulkanContext();
    CacheFolder folder;
    std::vector<std::thread> threads;
    std::vector<std::vector<std::string>> notes(4);
    for (std::size_t i = 0; i < notes.size(); ++i) {
        threads.emplace_back([&, i] {
            SpecializationValues values;
            notes[i] = argsPipeline(context, folder.path(), values)->notes();
        });
    }
    for (std::thread& t : threads) t.join();
    for (const auto& n : notes) EXPECT_TRUE(n.empty()) << n.front();
    onlyFileIn(folder.path());
    SpecializationValues values;
    EXPECT_TRUE(argsPipeline(context, folder.path(), values)->warmCache());
}

}  // namespace
}  // namespace eclair
