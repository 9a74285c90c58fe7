// Fuzz target: a fixture folder as the OpenNI2 fixture driver opens it. The input holds meta.json,
// frames.csv, frame 0's depth PNG and its colour PNG (fuzz_input.hpp's sized parts; an empty frames.csv
// part leaves the file out, as a fixture may); they are written to a scratch folder and opened.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "fixture_folder.hpp"
#include "fuzz_input.hpp"

namespace {

void write_file(const std::string &path, const std::string &bytes) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd < 0) amb::fuzz::property_failed("fixture_folder", "cannot write the scratch folder");
    const bool written = ::write(fd, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size());
    ::close(fd);
    if (!written) amb::fuzz::property_failed("fixture_folder", "cannot write the scratch folder");
}

// A scratch folder for the life of the process, removed at its end.
struct Scratch {
    Scratch() {
        const char *tmp = std::getenv("TMPDIR");
        std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/amb-fuzz-fixture-XXXXXX";
        if (!::mkdtemp(pattern.data())) amb::fuzz::property_failed("fixture_folder", "no scratch folder");
        path = pattern;
        ::mkdir((path + "/frames").c_str(), 0700);
    }
    ~Scratch() {
        for (const char *file : {"/meta.json", "/frames.csv", "/frames/000000.depth.png", "/frames/000000.rgb.png"})
            ::unlink((path + file).c_str());
        ::rmdir((path + "/frames").c_str());
        ::rmdir(path.c_str());
    }
    std::string path;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    static Scratch scratch;
    const std::vector<std::string> part = amb::fuzz::sized_parts(data, size, 4);
    write_file(scratch.path + "/meta.json", part[0]);
    if (part[1].empty())
        ::unlink((scratch.path + "/frames.csv").c_str());
    else
        write_file(scratch.path + "/frames.csv", part[1]);
    write_file(scratch.path + "/frames/000000.depth.png", part[2]);
    write_file(scratch.path + "/frames/000000.rgb.png", part[3]);
    amb::openni2::FixtureFolder folder;
    std::string why;
    if (!folder.open(scratch.path, why)) {
        if (why.empty()) amb::fuzz::property_failed("fixture_folder", "a refusal without a reason");
        return 0;
    }
    if (folder.frame_count() != 1) amb::fuzz::property_failed("fixture_folder", "frames that are not in the folder");
    const amb::openni2::FixtureCamera &camera = folder.camera();
    if (camera.width < 1 || camera.height < 1 || camera.width > 4096 || camera.height > 4096)
        amb::fuzz::property_failed("fixture_folder", "a camera size beyond the driver's bounds");
    return 0;
}
