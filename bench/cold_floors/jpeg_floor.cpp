// The decode floor of a cold render: JPEG files decoded to RGBA by TurboJPEG exactly as
// engine/assets/image_jpeg.cpp does (tjDecompress2, TJPF_RGBA, no flags), on N threads taking
// files in turn, nothing else. Prints the wall ms of the whole batch, best of REPEAT.
// Built and run by bench/cold_floors.sh.
#include <turbojpeg.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <thread>
#include <vector>

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: jpeg_floor THREADS REPEAT FILE.jpg...\n");
        return 2;
    }
    const int threads = std::atoi(argv[1]), repeat = std::atoi(argv[2]);
    std::vector<std::vector<unsigned char>> files;
    for (int i = 3; i < argc; ++i) {
        std::ifstream in(argv[i], std::ios::binary);
        files.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    double best = 1e30;
    for (int r = 0; r < repeat; ++r) {
        std::atomic<std::size_t> next{0};
        const auto t0 = std::chrono::steady_clock::now();
        std::vector<std::thread> pool;
        for (int t = 0; t < threads; ++t)
            pool.emplace_back([&] {
                tjhandle tj = tjInitDecompress();
                for (std::size_t i; (i = next++) < files.size();) {
                    int w = 0, h = 0, sub = 0, cs = 0;
                    tjDecompressHeader3(tj, files[i].data(), files[i].size(), &w, &h, &sub, &cs);
                    std::vector<unsigned char> rgba(static_cast<std::size_t>(w) * h * 4);
                    if (tjDecompress2(tj, files[i].data(), files[i].size(), rgba.data(), w, 0, h, TJPF_RGBA, 0) != 0)
                        std::abort();
                }
                tjDestroy(tj);
            });
        for (auto& t : pool) t.join();
        best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::printf("jpeg decode, %zu files, %d threads: best of %d %.1f ms\n", files.size(), threads, repeat, best);
}
