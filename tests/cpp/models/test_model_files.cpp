// The kinematic model's files: JSON that reads back exactly, refuses bad files naming the key, a DH table
// whose forward kinematics is the model's, and atomic replacement.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "atomic_file.hpp"
#include "dh_table.hpp"
#include "model_json.hpp"
#include "urdf.hpp"

namespace {

using namespace amb::host;

// A 4-joint arm: a neck-like joint, a prismatic joint, two revolute ones; robot numbering shuffled.
KinematicModel sample_model() {
    KinematicModel m;
    m.robot = "test_arm";
    auto add = [&](const char *name, int type, int robot_joint, std::array<double, 3> u, std::array<double, 3> c,
                   double reference) {
        ModelJoint j;
        j.name = name;
        j.joint.type = type;
        j.joint.robot_joint = robot_joint;
        const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        for (int k = 0; k < 3; ++k) {
            j.joint.direction[k] = u[k] / n;
            j.joint.point[k] = c[k];
        }
        j.joint.reference_position = reference;
        j.limits = {-1.5, 1.5};
        j.max_speed = 0.5;
        j.measurement = {120, 1e-3, 2e-4, 0.998};
        m.joints.push_back(j);
    };
    add("tilt", AMB_JOINT_REVOLUTE, 1, {-1, 0.1, 0}, {0, -0.05, -0.02}, 0.1);
    add("slide", AMB_JOINT_PRISMATIC, 0, {0, 0.3, 1}, {0.1, 0.2, 0.9}, 0.05);
    add("shoulder", AMB_JOINT_REVOLUTE, 3, {0.2, 1, 0.1}, {0.2, 0.1, 0.8}, -0.3);
    add("wrist", AMB_JOINT_REVOLUTE, 2, {0, 0, 1}, {0.25, 0.3, 0.7}, 0.0);
    const double c = std::cos(0.4), s = std::sin(0.4);
    m.T_cam_hand_reference = {c, -s, 0, 0.3, s, c, 0, 0.32, 0, 0, 1, 0.65, 0, 0, 0, 1};
    return m;
}

std::array<double, 16> forward(const KinematicModel &model, const std::vector<double> &q) {
    std::unique_ptr<ModelChain> chain;
    EXPECT_TRUE(ModelChain::make(model, chain));
    std::array<double, 16> t{};
    EXPECT_EQ(amb_chain_forward(chain->chain(), q.data(), t.data()), AMB_OK);
    return t;
}

std::array<double, 16> multiply(const std::array<double, 16> &a, const std::array<double, 16> &b) {
    std::array<double, 16> c{};
    for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k)
            for (int j = 0; j < 4; ++j) c[4 * r + j] += a[4 * r + k] * b[4 * k + j];
    return c;
}

std::array<double, 16> dh_link(double theta, double d, double a, double alpha) {
    const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
    return {ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st, 0, sa, ca, d, 0, 0, 0, 1};
}

class ModelFiles : public ::testing::Test {
protected:
    void SetUp() override {
        folder = std::filesystem::temp_directory_path() /
                 ("amb_model_files_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(folder);
    }
    void TearDown() override { std::filesystem::remove_all(folder); }
    std::filesystem::path folder;
};

TEST_F(ModelFiles, JsonReadsBackExactly) {
    const KinematicModel model = sample_model();
    const std::string path = (folder / "model.json").string();
    ASSERT_TRUE(write_model_json(model, path));
    KinematicModel back;
    const Status s = read_model_json(path, back);
    ASSERT_TRUE(s) << s.message();
    EXPECT_EQ(back.robot, model.robot);
    EXPECT_EQ(back.T_cam_hand_reference, model.T_cam_hand_reference);
    ASSERT_EQ(back.joints.size(), model.joints.size());
    for (std::size_t i = 0; i < model.joints.size(); ++i) {
        const ModelJoint &a = model.joints[i], &b = back.joints[i];
        EXPECT_EQ(a.name, b.name);
        EXPECT_EQ(a.joint.type, b.joint.type);
        EXPECT_EQ(a.joint.robot_joint, b.joint.robot_joint);
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(a.joint.direction[k], b.joint.direction[k]);
            EXPECT_EQ(a.joint.point[k], b.joint.point[k]);
        }
        EXPECT_EQ(a.joint.reference_position, b.joint.reference_position);
        EXPECT_EQ(a.limits.lower_rad, b.limits.lower_rad);
        EXPECT_EQ(a.max_speed, b.max_speed);
        EXPECT_EQ(a.measurement.poses, b.measurement.poses);
        EXPECT_EQ(a.measurement.direction_sigma_rad, b.measurement.direction_sigma_rad);
    }
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder), std::filesystem::directory_iterator()), 1)
        << "no temporary file is left";
}

TEST_F(ModelFiles, BadJsonIsRefusedNamingTheKey) {
    const std::string good = model_to_json(sample_model());
    auto refused = [&](const std::string &from, const std::string &to, const std::string &reason) {
        std::string text = good;
        const std::size_t at = text.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
        KinematicModel model;
        const Status s = model_from_json(text, "model.json", model);
        EXPECT_FALSE(s);
        EXPECT_NE(s.message().find(reason), std::string::npos) << s.message();
    };
    refused("\"schema\": 1", "\"schema\": 7", "model.json: schema: must be 1");
    refused("\"name\": \"slide\"", "\"name\": \"tilt\"", "joints[1] (tilt): the name is used twice");
    refused("\"type\": \"prismatic\"", "\"type\": \"screw\"", "joints[1].type");
    refused("\"robot_joint\": 3", "\"robot_joint\": 1", "joints[2] (shoulder).robot_joint: 1 does not number");
    refused("\"max_speed\": 0.5", "\"max_speed\": \"fast\"", "joints[0].max_speed: must be a number");
    refused("\"lower\": -1.5", "\"lower\": 2.5", "joints[0] (tilt).limits");
    refused("\"kind\"", "\"sort\"", "kind: must be");
    refused("\"point\"", "\"spot\"", "joints[0].point: missing");
    // Integers are not cut down to fit (2^32 + 1 read as 1), names go into CSV and URDF as they are, and a
    // reference or a pose count must make sense.
    refused("\"schema\": 1", "\"schema\": 4294967297", "model.json: schema: must be 1");
    refused("\"robot_joint\": 3", "\"robot_joint\": 4294967299", "joints[2].robot_joint: must be an integer from 0 to");
    refused("\"poses\": 120", "\"poses\": -1", "joints[0].measurement.poses: must be an integer from 0 to");
    refused("\"name\": \"slide\"", "\"name\": \"sli,de\"", "joints[1].name: letters, digits");
    refused("\"name\": \"slide\"", "\"name\": \"sli de\"", "joints[1].name: letters, digits");
    refused("\"name\": \"slide\"", "\"name\": \"sli\\nde\"", "joints[1].name: letters, digits");
    refused("\"reference_position\": 0.1", "\"reference_position\": 7.0", "joints[0] (tilt).reference_position: 7");
    // libcore's own checks come through with its words.
    KinematicModel long_axis = sample_model();
    long_axis.joints[2].joint.direction[0] = 3.0;
    const Status s = check_model(long_axis);
    EXPECT_NE(s.message().find("joint 2 direction has length"), std::string::npos) << s.message();
    KinematicModel none;
    EXPECT_FALSE(model_from_json("{\"schema\": 1,", "broken.json", none));
}

TEST_F(ModelFiles, DhTableHasTheModelsForwardKinematics) {
    const KinematicModel model = sample_model();
    const std::string path = (folder / "dh.csv").string();
    ASSERT_TRUE(write_dh_table(model, path));
    std::ifstream file(path);
    std::string line;
    auto matrix_from_comment = [&](const std::string &comment) {
        std::istringstream in(comment.substr(comment.find(':') + 1));
        std::array<double, 16> m{};
        for (double &x : m) in >> x;
        return m;
    };
    std::getline(file, line);
    const std::array<double, 16> base = matrix_from_comment(line);
    std::getline(file, line);
    const std::array<double, 16> tool = matrix_from_comment(line);
    std::getline(file, line);
    EXPECT_EQ(line, "name,type,robot_joint,theta_rad,d_m,a_m,alpha_rad");
    struct Row {
        bool revolute;
        int robot_joint;
        double theta, d, a, alpha;
    };
    std::vector<Row> rows;
    while (std::getline(file, line)) {
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream in(line);
        std::string name, type;
        Row r{};
        in >> name >> type >> r.robot_joint >> r.theta >> r.d >> r.a >> r.alpha;
        r.revolute = type == "revolute";
        rows.push_back(r);
    }
    ASSERT_EQ(rows.size(), model.joints.size());
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> reading(-1.0, 1.0);
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<double> q(4);
        for (double &x : q) x = reading(rng);
        std::array<double, 16> t = base;
        for (const Row &r : rows) {
            const double v = q[r.robot_joint];
            t = multiply(t, dh_link(r.theta + (r.revolute ? v : 0), r.d + (r.revolute ? 0 : v), r.a, r.alpha));
        }
        t = multiply(t, tool);
        const std::array<double, 16> expected = forward(model, q);
        for (int i = 0; i < 16; ++i) EXPECT_NEAR(t[i], expected[i], 1e-12);
    }
}

TEST_F(ModelFiles, UrdfNamesEveryJointWithItsLimits) {
    std::string urdf;
    ASSERT_TRUE(model_urdf(sample_model(), urdf));
    for (const char *expected : {"<link name=\"camera\"/>", "<joint name=\"slide\" type=\"prismatic\">",
                                 "<joint name=\"wrist\" type=\"revolute\">", "<child link=\"hand\"/>",
                                 "lower=\"-1.5\" upper=\"1.5\""})
        EXPECT_NE(urdf.find(expected), std::string::npos) << expected;
}

TEST_F(ModelFiles, AtomicWritesReplaceWholeFilesAndReportFailures) {
    const std::string path = (folder / "file.txt").string();
    ASSERT_TRUE(write_file_atomically(path, "first"));
    ASSERT_TRUE(write_file_atomically(path, "second, longer"));
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "second, longer");
    const Status s = write_file_atomically((folder / "no_such_folder" / "x").string(), "x");
    EXPECT_EQ(s.code(), Status::Code::io_error);
    EXPECT_NE(s.message().find("no_such_folder"), std::string::npos);
}

TEST_F(ModelFiles, AtomicWritesFollowNoPlantedLinkAndKeepTheFilesPermissions) {
    // A link planted where the old writer put its temporary file: the victim it points to stays as it was.
    const std::string path = (folder / "model.urdf").string(), victim = (folder / "victim").string();
    std::ofstream(victim) << "precious";
    std::filesystem::create_symlink(victim, path + ".tmp");
    ASSERT_TRUE(write_file_atomically(path, "new"));
    std::ifstream in(victim);
    EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), "precious");
    // A file only its owner may read stays so when it is replaced.
    ASSERT_EQ(::chmod(path.c_str(), 0600), 0);
    ASSERT_TRUE(write_file_atomically(path, "newer"));
    EXPECT_EQ(std::filesystem::status(path).permissions(),
              std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
}

}  // namespace
