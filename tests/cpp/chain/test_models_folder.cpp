// The models folder: run.jsonl written and read back, a folder with a run refused unless resumed, a corrupt
// record refused naming its line with nothing touched, files checked against their digests.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hand_location_file.hpp"
#include "models_folder.hpp"

namespace {

using amb::host::LayerRecord;
using amb::host::ModelsFolder;

// The folders the tests made, removed when they end.
struct MadeFolders {
    std::vector<std::string> paths;
    ~MadeFolders() {
        for (const std::string &path : paths) std::system(("rm -rf '" + path + "'").c_str());
    }
} made_folders;

std::string fresh_folder(const char *name) {
    const std::string path = ::testing::TempDir() + "amb_models_" + name + "_" + std::to_string(::getpid());
    std::system(("rm -rf '" + path + "'").c_str());
    made_folders.paths.push_back(path);
    return path;
}

std::string contents(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

void put(const std::string &path, const std::string &text) { std::ofstream(path, std::ios::binary) << text; }

LayerRecord finished(ModelsFolder &folder) {
    LayerRecord record;
    record.layer = "hand_model";
    record.ok = true;
    record.reason = "20000 surfels";
    record.figures = {{"frames", 363}};
    record.robot_start_s = 10.5;
    record.robot_time_s = 24.3;
    record.peak_rss_bytes = 31940608;
    record.inputs = amb::host::digest("inputs");
    record.readings = {0.1, -0.2};
    EXPECT_TRUE(folder.write("hand_model.json", "{}\n", record));
    return record;
}

TEST(ModelsFolder, RecordsAreWrittenAndReadBackWhenResumed) {
    const std::string path = fresh_folder("records");
    ModelsFolder folder;
    ASSERT_TRUE(folder.open(path + "/nested", false));
    const LayerRecord record = finished(folder);
    ASSERT_TRUE(folder.write_records({record}));
    ModelsFolder again;
    ASSERT_TRUE(again.open(path + "/nested", true));
    ASSERT_EQ(again.earlier_records().size(), 1u);
    const LayerRecord &back = again.earlier_records()[0];
    EXPECT_EQ(back.layer, "hand_model");
    EXPECT_TRUE(back.ok);
    EXPECT_EQ(back.figures["frames"], 363);
    EXPECT_DOUBLE_EQ(back.robot_start_s, 10.5);
    EXPECT_EQ(back.peak_rss_bytes, 31940608u);
    EXPECT_EQ(back.outputs, record.outputs);
    EXPECT_EQ(back.readings, record.readings);
    EXPECT_TRUE(again.intact(back));
}

TEST(ModelsFolder, AFolderHoldingARunIsRefusedUnlessResumed) {
    const std::string path = fresh_folder("refused");
    ModelsFolder folder;
    ASSERT_TRUE(folder.open(path, false));
    ASSERT_TRUE(folder.write_records({finished(folder)}));
    ModelsFolder again;
    const amb::host::Status s = again.open(path, false);
    EXPECT_FALSE(s);
    EXPECT_EQ(s.message(), path + " holds a run already (run.jsonl): resume it or choose another folder");
}

TEST(ModelsFolder, ACorruptRecordIsRefusedNamingItsLineAndNothingIsTouched) {
    const std::string path = fresh_folder("corrupt");
    ModelsFolder folder;
    ASSERT_TRUE(folder.open(path, false));
    ASSERT_TRUE(folder.write_records({finished(folder)}));
    const std::string records = contents(path + "/run.jsonl");
    for (const std::string &bad : {records + "{not json\n", records + "{\"layer\": \"centre\"}\n",
                                   records + "[1, 2]\n"}) {
        put(path + "/run.jsonl", bad);
        ModelsFolder again;
        const amb::host::Status s = again.open(path, true);
        ASSERT_FALSE(s);
        EXPECT_EQ(s.message().rfind(path + "/run.jsonl:2: ", 0), 0u) << s.message();
        EXPECT_EQ(contents(path + "/run.jsonl"), bad);
        EXPECT_EQ(contents(path + "/hand_model.json"), "{}\n");
    }
}

TEST(ModelsFolder, AFileChangedSinceItWasWrittenIsNotIntact) {
    const std::string path = fresh_folder("changed");
    ModelsFolder folder;
    ASSERT_TRUE(folder.open(path, false));
    const LayerRecord record = finished(folder);
    EXPECT_TRUE(folder.intact(record));
    put(path + "/hand_model.json", "{\"changed\": true}\n");
    EXPECT_FALSE(folder.intact(record));
    std::string bytes;
    EXPECT_EQ(folder.read("hand_model.json", record, bytes).message(),
              path + "/hand_model.json: changed since hand_model wrote it");
    ::unlink((path + "/hand_model.json").c_str());
    EXPECT_EQ(folder.read("hand_model.json", record, bytes).message(), path + "/hand_model.json: missing");
}

TEST(HandLocationFile, AFoundHandRoundTripsWithItsRestFrame) {
    const std::string path = fresh_folder("location");
    ModelsFolder folder;
    ASSERT_TRUE(folder.open(path, false));
    amb::host::HandLocation location;
    location.outcome = amb::host::HandLocationOutcome::found;
    location.reason = "one group";
    location.box = {100, 80, 48, 40};
    location.x = 124.0;
    location.y = 100.0;
    location.blocks = 5;
    location.block_mask = {0, 1, 1, 0, 1, 1};
    amb::host::WaveEpisodeResult episode;
    episode.blocks_x = 3;
    episode.blocks_y = 2;
    episode.rest_image.assign(8 * 6, 7);
    episode.rest_image[5] = 200;
    location.episodes.push_back(episode);
    LayerRecord record;
    record.layer = "centre";
    ASSERT_TRUE(amb::host::write_hand_location(folder, "centre", location, 8, 6, {0.5, 0.25}, record));
    amb::host::HandLocation back;
    std::vector<double> readings;
    ASSERT_TRUE(amb::host::read_hand_location(folder, "centre", record, 8, 6, back, readings));
    EXPECT_EQ(back.box.x, 100);
    EXPECT_EQ(back.box.height, 40);
    EXPECT_DOUBLE_EQ(back.x, 124.0);
    EXPECT_EQ(back.block_mask, location.block_mask);
    EXPECT_EQ(back.episodes.back().rest_image, episode.rest_image);
    EXPECT_EQ(readings, (std::vector<double>{0.5, 0.25}));
    // A camera of another size cannot use the rest frame.
    EXPECT_FALSE(amb::host::read_hand_location(folder, "centre", record, 640, 480, back, readings));
}

}  // namespace
