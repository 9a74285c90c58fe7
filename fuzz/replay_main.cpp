// The fuzz targets without libFuzzer: each argument, a file or a folder of files (in name order), is fed
// to the target once. The normal and sanitized builds run the committed inputs of every target this way
// (meson test), so an input that once crashed a parser keeps being tried. A folder with no file fails:
// a replay of nothing proves nothing.
#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

namespace {

std::vector<std::string> files_of(const std::string &path) {
    struct stat s {};
    if (::stat(path.c_str(), &s) != 0) return {};
    if (!S_ISDIR(s.st_mode)) return {path};
    std::vector<std::string> files;
    if (DIR *dir = ::opendir(path.c_str())) {
        while (const dirent *entry = ::readdir(dir)) {
            const std::string file = path + "/" + entry->d_name;
            if (entry->d_name[0] != '.' && ::stat(file.c_str(), &s) == 0 && S_ISREG(s.st_mode)) files.push_back(file);
        }
        ::closedir(dir);
    }
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace

int main(int argc, char **argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s FILE_OR_FOLDER...\n", argv[0]);
        return 2;
    }
    for (int i = 1; i < argc; ++i) {
        const std::vector<std::string> files = files_of(argv[i]);
        if (files.empty()) {
            std::fprintf(stderr, "%s: no input to replay\n", argv[i]);
            return 1;
        }
        for (const std::string &file : files) {
            std::ifstream in(file, std::ios::binary);
            const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
        }
        std::printf("%s: %zu inputs replayed\n", argv[i], files.size());
    }
    return 0;
}
