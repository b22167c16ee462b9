// speculum_image_diff A.png B.png [--max-mean M] [--min-mean M]: the mean and max absolute
// difference per channel (RGB) of two images of the same size. Exits 0 when the mean is within
// the bounds, 1 when not, 2 when the images cannot be compared. A test tool of the viewer tests.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "speculum/error.hpp"
#include "speculum/image.hpp"

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s A.png B.png [--max-mean M] [--min-mean M]\n", argv[0]);
        return 2;
    }
    double max_mean = 1e9, min_mean = -1.0;
    for (int i = 3; i + 1 < argc; i += 2) {
        const std::string flag = argv[i];
        if (flag == "--max-mean") max_mean = std::atof(argv[i + 1]);
        else if (flag == "--min-mean") min_mean = std::atof(argv[i + 1]);
        else {
            std::fprintf(stderr, "unknown option %s\n", flag.c_str());
            return 2;
        }
    }
    try {
        const speculum::Image a = speculum::readImage(argv[1]);
        const speculum::Image b = speculum::readImage(argv[2]);
        if (a.width != b.width || a.height != b.height) {
            std::fprintf(stderr, "sizes differ: %dx%d vs %dx%d\n", a.width, a.height, b.width, b.height);
            return 1;
        }
        double sum[3] = {0, 0, 0};
        int max_diff = 0;
        for (std::size_t i = 0; i < a.rgba.size(); i += 4)
            for (int c = 0; c < 3; ++c) {
                const int d = std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c]));
                sum[c] += d;
                max_diff = std::max(max_diff, d);
            }
        const double pixels = double(a.width) * a.height;
        double worst = 0;
        for (double& s : sum) worst = std::max(worst, s /= pixels);
        std::printf("mean abs difference r %.4f g %.4f b %.4f, max %d\n", sum[0], sum[1], sum[2], max_diff);
        if (worst > max_mean) {
            std::fprintf(stderr, "mean difference %.4f exceeds %.4f\n", worst, max_mean);
            return 1;
        }
        if (worst < min_mean) {
            std::fprintf(stderr, "mean difference %.4f is below %.4f: the images should differ\n", worst, min_mean);
            return 1;
        }
        return 0;
    } catch (const speculum::Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
}
