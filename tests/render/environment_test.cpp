// Environment-map reflections, checked against the geometry: which cube face and texel a view or
// reflection direction must show, which wall a reflection ray must hit, how probes update.
#include <filesystem>
#include <initializer_list>
#include <optional>

#include <nlohmann/json.hpp>

#include "../unit/test_dir.hpp"
#include "render/display.hpp"
#include "render_fixture.hpp"

namespace speculum::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr int kW = 160, kH = 120;

json vec(glm::vec3 v) { return {v.x, v.y, v.z}; }
json unlit(glm::u8vec3 c) { return {{"color", {c.r / 255.0, c.g / 255.0, c.b / 255.0}}, {"unlit", true}}; }
json chrome(bool double_sided = false) {
    return {{"color", {1, 1, 1}}, {"metallic", 1}, {"roughness", 0}, {"double_sided", double_sided}};
}

// Where the ray meets the sphere first, if it does.
std::optional<glm::vec3> hitSphere(const Ray& ray, glm::vec3 centre, float radius) {
    const glm::vec3 oc = ray.origin - centre;
    const float b = glm::dot(oc, ray.direction);
    const float disc = b * b - (glm::dot(oc, oc) - radius * radius);
    if (disc < 0.0f) return std::nullopt;
    const float t = -b - std::sqrt(disc);
    if (t <= 0.0f) return std::nullopt;
    return ray.origin + t * ray.direction;
}

// The index of the colour nearest to a pixel.
int nearest(glm::u8vec4 px, const std::vector<glm::u8vec3>& colours) {
    int best = 0, best_d = 1 << 30;
    for (std::size_t i = 0; i < colours.size(); ++i) {
        const int d = maxChannelDifference(px, colours[i]);
        if (d < best_d) best_d = d, best = static_cast<int>(i);
    }
    return best;
}

// Major axis of a direction as an OpenGL cube face index (+X −X +Y −Y +Z −Z), and how clearly
// it is major (the second-largest component over the largest).
int majorFace(glm::vec3 d, float* ambiguity = nullptr) {
    const glm::vec3 a = glm::abs(d);
    int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
    if (ambiguity) {
        const float largest = a[axis];
        const float second = std::max(a[(axis + 1) % 3], a[(axis + 2) % 3]);
        *ambiguity = second / largest;
    }
    return axis * 2 + (d[axis] < 0.0f ? 1 : 0);
}

// A cube room of six inward-facing unlit walls, half-size h, centred at `centre`.
const std::vector<glm::u8vec3> kWallColours = {{220, 40, 40}, {40, 200, 40}, {40, 60, 230},
                                               {230, 220, 40}, {40, 220, 220}, {220, 40, 220}};
void addRoom(json& scene, glm::vec3 centre, glm::vec3 half) {
    // +X wall faces −x, and so on: quads face +z, turned to face the centre.
    const glm::vec3 rotations[6] = {{0, -90, 0}, {0, 90, 0}, {90, 0, 0}, {-90, 0, 0}, {0, 180, 0}, {0, 0, 0}};
    const glm::vec3 offsets[6] = {{half.x, 0, 0}, {-half.x, 0, 0}, {0, half.y, 0},
                                  {0, -half.y, 0}, {0, 0, half.z}, {0, 0, -half.z}};
    const glm::vec2 sizes[6] = {{2 * half.z, 2 * half.y}, {2 * half.z, 2 * half.y}, {2 * half.x, 2 * half.z},
                                {2 * half.x, 2 * half.z}, {2 * half.x, 2 * half.y}, {2 * half.x, 2 * half.y}};
    for (int f = 0; f < 6; ++f)
        scene["objects"].push_back({{"name", "wall" + std::to_string(f)}, {"shape", "quad"},
                                    {"size", {sizes[f].x * 1.01, sizes[f].y * 1.01}},
                                    {"transform", {{"translate", vec(centre + offsets[f])}, {"rotate", vec(rotations[f])}}},
                                    {"material", unlit(kWallColours[f])}});
}

// The same room with each wall in two halves of two tones, split through its centre (±X walls
// along z, the others along x): twelve regions, whose borders show where reflections land.
std::vector<glm::u8vec3> splitColours() {
    std::vector<glm::u8vec3> out;
    for (glm::u8vec3 c : kWallColours) {
        out.push_back(c);
        out.push_back(glm::u8vec3(glm::ivec3(c) / 3));
    }
    return out;
}
int splitAxis(int wall) { return wall < 2 ? 2 : 0; }
void addSplitRoom(json& scene, glm::vec3 centre, glm::vec3 half) {
    const std::vector<glm::u8vec3> colours = splitColours();
    const glm::vec3 rotations[6] = {{0, -90, 0}, {0, 90, 0}, {90, 0, 0}, {-90, 0, 0}, {0, 180, 0}, {0, 0, 0}};
    for (int f = 0; f < 6; ++f) {
        const int axis = f / 2, split = splitAxis(f), third = 3 - axis - split;
        for (int side = 0; side < 2; ++side) {
            glm::vec3 at = centre;
            at[axis] += (f % 2 ? -1.0f : 1.0f) * half[axis];
            at[split] += (side == 0 ? 0.5f : -0.5f) * half[split];
            // Quad sizes are in the quad's own (x, y) after its rotation: work out which world
            // axes they span.
            glm::vec3 extent{0.0f};
            extent[split] = half[split] * 1.005f;
            extent[third] = 2.0f * half[third] * 1.005f;
            const glm::mat3 turn = glm::mat3(Transform{{}, rotations[f], {1, 1, 1}}.matrix());
            const glm::vec3 local = glm::abs(glm::transpose(turn) * extent);
            scene["objects"].push_back({{"name", "wall" + std::to_string(f) + "_" + std::to_string(side)},
                                        {"shape", "quad"}, {"size", {local.x, local.y}},
                                        {"transform", {{"translate", vec(at)}, {"rotate", vec(rotations[f])}}},
                                        {"material", unlit(colours[std::size_t(f * 2 + side)])}});
        }
    }
}

json baseScene(glm::vec3 eye, glm::vec3 target, float fov = 50) {
    return {{"camera", {{"position", vec(eye)}, {"target", vec(target)}, {"fov_y", fov}, {"near", 0.05}, {"far", 50}}},
            {"environment", {{"color", {0, 0, 0}}}},
            {"lights", json::array()},
            {"objects", json::array()},
            {"render", {{"msaa", 1}}}};
}

// Checks each sphere pixel against the wall predicted for it; returns the share that matches.
template <typename Predict>
double shareMatching(const Scene& scene, const Image& img, glm::vec3 centre, float radius, Predict predict,
                     int* counted = nullptr, const std::vector<glm::u8vec3>& colours = kWallColours) {
    int total = 0, ok = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const Ray ray = pixelRay(scene.camera, kW, kH, x, y);
            const auto hit = hitSphere(ray, centre, radius);
            if (!hit) continue;
            const glm::vec3 n = glm::normalize(*hit - centre);
            if (glm::dot(n, -ray.direction) < 0.3f) continue;  // grazing: pixels mix with the silhouette
            const glm::vec3 r = glm::reflect(ray.direction, n);
            const int expected = predict(*hit, r);
            if (expected < 0) continue;  // too close to an edge to tell
            ++total;
            if (nearest(img.at(x, y), colours) == expected &&
                maxChannelDifference(img.at(x, y), colours[expected]) <= 12)
                ++ok;
        }
    if (counted) *counted = total;
    return total ? double(ok) / total : 0.0;
}

TEST(Probes, MirrorSphereShowsTheWallItsLookupFromTheProbePredicts) {
    json s = baseScene({0.4f, 0.5f, 2.4f}, {0, 0, 0});
    addRoom(s, {0, 0, 0}, {3, 3, 3});
    // Double-sided, so that a probe seeing its own object would see the sphere's inside everywhere.
    s["objects"].push_back({{"name", "ball"}, {"shape", "sphere"}, {"radius", 0.8}, {"material", chrome(true)},
                            {"probe", {{"resolution", 64}}}});
    const Scene scene = parse(s.dump());
    const Image img = render(scene, kW, kH);
    int counted = 0;
    // From the probe at the room's centre, the lookup direction r hits the wall of r's major axis.
    const double share = shareMatching(scene, img, {0, 0, 0}, 0.8f, [](glm::vec3, glm::vec3 r) {
        float ambiguity = 0;
        const int face = majorFace(r, &ambiguity);
        return ambiguity > 0.9f ? -1 : face;
    }, &counted);
    EXPECT_GT(counted, 1500);
    EXPECT_GT(share, 0.97);
}

TEST(Probes, BoxProjectionShowsTheWallsExactReflectionRaysHit) {
    const glm::vec3 lo{-3, 0, -3}, hi{3, 3, 3};
    const glm::vec3 centre{1.6f, 0.9f, 1.0f};
    const float radius = 0.65f;
    json s = baseScene({-1.0f, 1.5f, 2.8f}, centre, 30);
    addSplitRoom(s, (lo + hi) * 0.5f, (hi - lo) * 0.5f);
    s["objects"].push_back({{"name", "ball"}, {"shape", "sphere"}, {"radius", radius},
                            {"transform", {{"translate", vec(centre)}}}, {"material", chrome()},
                            {"probe", {{"resolution", 128}, {"box_projection", {{"min", vec(lo)}, {"max", vec(hi)}}}}}});
    const glm::vec3 room_centre = (lo + hi) * 0.5f;
    // The wall half where a ray from `p` along `r` leaves the box, away from every border.
    auto region = [&](glm::vec3 p, glm::vec3 r) {
        const glm::vec3 t_far = glm::max((hi - p) / r, (lo - p) / r);
        const float t = std::min({t_far.x, t_far.y, t_far.z});
        const glm::vec3 q = p + t * r;
        const int axis = t == t_far.x ? 0 : (t == t_far.y ? 1 : 2);
        const int wall = axis * 2 + (r[axis] < 0.0f ? 1 : 0);
        const int split = splitAxis(wall);
        for (int other = 0; other < 3; ++other)
            if (other != axis && (q[other] - lo[other] < 0.12f || hi[other] - q[other] < 0.12f)) return -1;
        if (std::abs(q[split] - room_centre[split]) < 0.12f) return -1;
        return wall * 2 + (q[split] >= room_centre[split] ? 0 : 1);
    };
    const std::vector<glm::u8vec3> colours = splitColours();
    const Scene with = parse(s.dump());
    const Image corrected_image = render(with, kW, kH);
    s["objects"].back()["probe"].erase("box_projection");
    const Scene without = parse(s.dump());
    const Image plain_image = render(without, kW, kH);
    int counted = 0;
    const double corrected = shareMatching(with, corrected_image, centre, radius, region, &counted, colours);
    const double plain = shareMatching(without, plain_image, centre, radius, region, nullptr, colours);
    // Without the correction the lookup behaves as if the shaded point were at the probe.
    const double plain_as_centred = shareMatching(
        without, plain_image, centre, radius, [&](glm::vec3, glm::vec3 r) { return region(centre, r); }, nullptr, colours);
    EXPECT_GT(counted, 1000);
    EXPECT_GT(corrected, 0.97);
    EXPECT_GT(plain_as_centred, 0.97);
    // Without it, the walls land in the wrong places on a clearly larger share of the ball.
    EXPECT_GT(1.0 - plain, 0.04);
    EXPECT_GT(1.0 - plain, 5.0 * (1.0 - corrected));
}

// Six 16² faces, each its own colour, the upper half (image rows 0–7) brighter.
class CubemapEnvironment : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = freshTestDir("speculum_cubemap_");
        const glm::u8vec3 base[6] = {{150, 30, 30}, {30, 140, 30}, {30, 40, 150}, {150, 140, 20}, {20, 140, 140}, {140, 30, 140}};
        for (int f = 0; f < 6; ++f) {
            lower_.push_back(base[f]);
            upper_.push_back(glm::u8vec3(glm::min(glm::ivec3(base[f]) + 90, glm::ivec3(255))));
            Image img{16, 16, {}};
            for (int y = 0; y < 16; ++y)
                for (int x = 0; x < 16; ++x) {
                    const glm::u8vec3 c = y < 8 ? upper_[f] : lower_[f];
                    img.rgba.insert(img.rgba.end(), {c.r, c.g, c.b, 255});
                }
            faces_.push_back((dir_ / ("face" + std::to_string(f) + ".png")).string());
            writePng(img, faces_.back());
        }
        for (int f = 0; f < 6; ++f) colours_.push_back(upper_[f]), colours_.push_back(lower_[f]);
    }
    // The OpenGL face selection table: the face, and whether t < 1/2 (the image's upper half),
    // or -1 near a face or half boundary.
    int expectedColour(glm::vec3 d) const {
        float ambiguity = 0;
        const int face = majorFace(d, &ambiguity);
        if (ambiguity > 0.9f) return -1;
        const float ma = std::abs(d[face / 2]);
        const float tc[6] = {-d.y, -d.y, d.z, -d.z, -d.y, -d.y};
        const float t = (tc[face] / ma + 1.0f) * 0.5f;
        if (std::abs(t - 0.5f) < 0.08f) return -1;
        return face * 2 + (t < 0.5f ? 0 : 1);
    }
    json scene(glm::vec3 eye, glm::vec3 target) const {
        json s = baseScene(eye, target, 90);
        s["environment"] = {{"cubemap", faces_}};
        s["objects"].push_back({{"name", "ball"}, {"shape", "sphere"}, {"radius", 0.5}, {"material", chrome()}});
        return s;
    }
    fs::path dir_;
    std::vector<std::string> faces_;
    std::vector<glm::u8vec3> upper_, lower_, colours_;
};

TEST_F(CubemapEnvironment, BackgroundAndMirrorShowTheFaceAndHalfTheLookupPredicts) {
    for (const auto& [eye, target] : {std::pair{glm::vec3(0.3f, 0.2f, 2.0f), glm::vec3(0, 0, 0)},
                                      std::pair{glm::vec3(-1.2f, -1.5f, 0.4f), glm::vec3(0, 0, 0)}}) {
        const Scene s = parse(scene(eye, target).dump());
        const Image img = render(s, kW, kH);
        int background = 0, background_ok = 0, mirror = 0, mirror_ok = 0;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                const Ray ray = pixelRay(s.camera, kW, kH, x, y);
                const auto hit = hitSphere(ray, {0, 0, 0}, 0.5f);
                glm::vec3 d = ray.direction;
                if (hit) {
                    const glm::vec3 n = glm::normalize(*hit);
                    if (glm::dot(n, -ray.direction) < 0.3f) continue;
                    d = glm::reflect(ray.direction, n);
                }
                const int expected = expectedColour(d);
                if (expected < 0) continue;
                const glm::u8vec4 px = img.at(x, y);
                const bool ok = nearest(px, colours_) == expected && maxChannelDifference(px, colours_[expected]) <= 6;
                (hit ? mirror : background) += 1;
                (hit ? mirror_ok : background_ok) += ok ? 1 : 0;
            }
        ASSERT_GT(background, 2000);
        ASSERT_GT(mirror, 300);
        EXPECT_GT(double(background_ok) / background, 0.99) << "eye " << eye.x << "," << eye.y << "," << eye.z;
        EXPECT_GT(double(mirror_ok) / mirror, 0.97) << "eye " << eye.x << "," << eye.y << "," << eye.z;
    }
}

// Under a sky cube the frame's colour is not cleared: every pixel is drawn over, by a surface or
// by the sky where the depth stays at the far plane. So nothing of the frame before may show:
// the same frame drawn after a magenta frame and after a green one (the same targets, the same
// size; drawn through the display pass, so that both the radiance and the displayed image hold
// the colour) must be the same image. With one sample and with four; with nothing but the
// camera's view (which then draws the displayed image), with a stencil mirror (whose surface
// then blends in the displayed image) and with a texture mirror and a probe too; with the
// stencil off, with SSR and in the stencil-levels debug view.
TEST_F(CubemapEnvironment, UnderASkyNoPixelKeepsTheFrameBefore) {
    const json lone = scene({0.3f, 1.2f, 3.0f}, {0, 0, 0});
    json stencil = lone;
    stencil["objects"].push_back({{"name", "floor"}, {"shape", "quad"}, {"size", {3, 3}},
                                  {"transform", {{"translate", {0, -0.6, 0}}, {"rotate", {-90, 0, 0}}}},
                                  {"material", {{"color", {0.1, 0.1, 0.1}}, {"roughness", 0.2}}},
                                  {"mirror", {{"reflectivity", 0.6}}}});
    json all = stencil;
    all["objects"].push_back({{"name", "pool"}, {"shape", "quad"}, {"size", {1, 1}},
                              {"transform", {{"translate", {1.4, -0.3, -1}}, {"rotate", {0, -30, 0}}}},
                              {"material", {{"color", {0.1, 0.1, 0.1}}, {"roughness", 0.2}}},
                              {"mirror", {{"reflectivity", 0.6}, {"method", "texture"}, {"roughness", 0.1}}}});
    all["objects"].push_back({{"name", "probed"}, {"shape", "sphere"}, {"radius", 0.3},
                              {"transform", {{"translate", {-1.1, 0, 0}}}}, {"material", chrome()},
                              {"probe", {{"resolution", 32}, {"update", "every_frame"}}}});
    for (const json* sc : std::initializer_list<const json*>{&lone, &stencil, &all})
        for (const int msaa : {1, 4})
            for (const char* option : {"render.stencil=true", "render.stencil=false", "render.ssr=true",
                                       "render.debug_view=\"stencil_levels\""}) {
                const std::vector<std::string> overrides = {"render.msaa=" + std::to_string(msaa), option};
                const std::string what = std::to_string(sc->at("objects").size()) + " objects, " + overrides[0] + ", " + option;
                std::vector<Image> images;
                for (const char* before : {"[1, 0, 1]", "[0, 1, 0]"}) {
                    std::vector<std::string> through_display = overrides;
                    through_display.push_back("render.debug_view=\"stencil_levels\"");
                    render(parse(std::string(R"({"environment": {"color": )") + before + R"(}, "objects": []})",
                                 through_display),
                           kW, kH);
                    images.push_back(render(parse(sc->dump(), overrides), kW, kH));
                }
                EXPECT_EQ(meanDifference(images[0], images[1]), 0.0) << what;
                int magenta = 0;
                for (int y = 0; y < kH; ++y)
                    for (int x = 0; x < kW; ++x)
                        magenta += maxChannelDifference(images[0].at(x, y), {255, 0, 255}) <= 40;
                EXPECT_EQ(magenta, 0) << what;
            }
}

// The same for a probe's faces, which a new scene would give new cube maps: one frame with an
// unlit magenta box around the probed ball fills its faces with magenta, and the next, the box
// moved away, must show the ball as a frame with the box away from the start does.
TEST_F(CubemapEnvironment, UnderASkyNoProbeTexelKeepsTheFrameBefore) {
    json sc = scene({0, 0.4f, 2.5f}, {0, 0, 0});
    sc["objects"][0]["probe"] = {{"resolution", 32}, {"update", "every_frame"}};
    sc["objects"].push_back({{"name", "cage"}, {"shape", "box"}, {"size", {1.4, 1.4, 1.4}},
                             {"material", unlit({255, 0, 255})}});
    sc["objects"][1]["material"]["double_sided"] = true;
    Scene s = parse(sc.dump());
    Object& cage = s.objects.at(1);
    Renderer& r = sharedRenderer();
    r.upload(s);
    r.render(s, kW, kH);
    cage.transform.translate = {0, 100, 0};  // out of the view and of the probe's faces
    r.render(s, kW, kH);
    r.render(s, kW, kH);  // the ball's look-up now reads the faces the frame before captured
    const Image after = r.readImage();
    const Image fresh = render(s, kW, kH);
    EXPECT_EQ(meanDifference(after, fresh), 0.0);
    int magenta = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) magenta += maxChannelDifference(after.at(x, y), {255, 0, 255}) <= 40;
    EXPECT_EQ(magenta, 0);
}

TEST_F(CubemapEnvironment, RoughnessWidensEdgesAndKeepsEnergy) {
    // Black everywhere but the +Z face's upper half, white: seen from +z, the sphere's centre
    // reflects +Z, and its centre column crosses the white/black edge at the centre row.
    std::vector<std::string> faces;
    for (int f = 0; f < 6; ++f) {
        Image img{32, 32, {}};
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) {
                const std::uint8_t v = f == 4 && y < 16 ? 255 : 0;
                img.rgba.insert(img.rgba.end(), {v, v, v, 255});
            }
        faces.push_back((dir_ / ("edge" + std::to_string(f) + ".png")).string());
        writePng(img, faces.back());
    }
    auto measure = [&](float roughness, double* mean) {
        json sc = scene({0, 0, 3.0f}, {0, 0, 0});
        sc["environment"]["cubemap"] = faces;
        sc["camera"]["fov_y"] = 30;
        sc["objects"][0]["material"]["roughness"] = roughness;
        const Scene s = parse(sc.dump());
        const Image img = render(s, kW, kH);
        // The centre column of the sphere, within 0.3 of its radius of the centre row (the
        // reflection stays inside the +Z face there).
        const int x = kW / 2;
        const glm::vec2 c = project(s.camera, kW, kH, {0, 0, 0});
        const float r_px = c.y - project(s.camera, kW, kH, {0, 0.5f, 0}).y;
        std::vector<float> column;
        // Radiance, not display values: prefiltering is linear, the display curve is not.
        auto radiance = [&](int px, int py) { return fromDisplay(glm::vec3(img.at(px, py)) / 255.0f).r; };
        const float white = fromDisplay(glm::vec3(1.0f)).r;
        for (int y = int(c.y - 0.3f * r_px); y <= int(c.y + 0.3f * r_px); ++y) column.push_back(radiance(x, y) / white);
        // Energy: the mean reflected radiance over the sphere's pixels (the same pixel weights at
        // every roughness, so the means compare).
        double sum = 0;
        int n = 0;
        for (int y = 0; y < kH; ++y)
            for (int xx = 0; xx < kW; ++xx)
                if (hitSphere(pixelRay(s.camera, kW, kH, xx, y), {0, 0, 0}, 0.5f)) sum += radiance(xx, y) / white, ++n;
        *mean = sum / std::max(n, 1);
        if (roughness == 0.0f) {
            EXPECT_GT(column.front(), 0.98f) << "white above the edge";
            EXPECT_LT(column.back(), 0.02f) << "black below it";
        }
        // Edge width: the fall across the window over its steepest step, in pixels.
        float steepest = 0.0f;
        for (std::size_t i = 1; i < column.size(); ++i) steepest = std::max(steepest, column[i - 1] - column[i]);
        const float fall = column.front() - column.back();
        EXPECT_GT(fall, 0.1f) << "the edge is still there at roughness " << roughness;
        return fall / std::max(steepest, 1e-3f);
    };
    double e0 = 0, e1 = 0, e2 = 0;
    const float w0 = measure(0.0f, &e0), w1 = measure(0.25f, &e1), w2 = measure(0.5f, &e2);
    std::printf("edge width %.2f %.2f %.2f px, mean radiance %.4f %.4f %.4f of white\n", w0, w1, w2, e0, e1, e2);
    EXPECT_LE(w0, 1.5f) << "a mirror reflects the edge sharply";
    EXPECT_LT(w0, w1);
    EXPECT_LT(w1, w2);
    // Prefiltering spreads the light, it does not make or lose it: the sphere's mean stays near
    // that of the sharp reflection.
    EXPECT_NEAR(e1, e0, 0.15 * e0);
    EXPECT_NEAR(e2, e0, 0.2 * e0);
}

// A probe sphere in the room and a white cube that moves from one side of it to the other.
json updateScene(const std::string& update) {
    json s = baseScene({0.3f, 0.6f, 2.2f}, {0, 0, 0});
    addRoom(s, {0, 0, 0}, {3, 3, 3});
    s["objects"].push_back({{"name", "ball"}, {"shape", "sphere"}, {"radius", 0.6}, {"material", chrome()},
                            {"probe", {{"resolution", 32}, {"update", update}}}});
    s["objects"].push_back({{"name", "cube"}, {"shape", "box"}, {"size", {0.8, 0.8, 0.8}},
                            {"transform", {{"translate", {1.6, 0.2, 0.8}}}}, {"material", unlit({255, 255, 255})}});
    return s;
}

std::vector<bool> ballMask(const Scene& s) {
    std::vector<bool> mask(std::size_t(kW) * kH, false);
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) mask[std::size_t(y) * kW + x] = hitSphere(pixelRay(s.camera, kW, kH, x, y), {0, 0, 0}, 0.6f).has_value();
    return mask;
}

// Renders frame 0 with the cube at its start, then `after` frames with it moved.
std::vector<Image> sequence(const std::string& update, int after) {
    Scene s = parse(updateScene(update).dump());
    Renderer& r = sharedRenderer();
    r.upload(s);  // fresh probes
    std::vector<Image> frames{r.renderImage(s, kW, kH)};
    s.find("cube")->transform.translate = {-1.6f, -0.2f, 0.9f};
    for (int i = 0; i < after; ++i) frames.push_back(r.renderImage(s, kW, kH));
    return frames;
}

TEST(Probes, UpdateModesFollowAMovingObjectAsTheySay) {
    const Scene s = parse(updateScene("every_frame").dump());
    const std::vector<bool> mask = ballMask(s);
    const std::vector<Image> every = sequence("every_frame", 6);
    const std::vector<Image> once = sequence("once", 6);
    const std::vector<Image> robin = sequence("round_robin", 6);
    // Every mode renders all six faces the first time: frame 0 is the same image in each.
    EXPECT_EQ(once[0].rgba, every[0].rgba) << "once starts complete";
    EXPECT_EQ(robin[0].rgba, every[0].rgba) << "round_robin starts complete";
    // The move shows in the ball at once with every_frame.
    ASSERT_GT(meanDifference(every[0], every[1], mask), 1.0);
    for (int i = 1; i <= 6; ++i) {
        EXPECT_LT(meanDifference(once[i], every[0], mask), 0.05) << "once must not follow, frame " << i;
        EXPECT_LT(meanDifference(every[i], every[1], mask), 0.05) << "every_frame is current, frame " << i;
    }
    // Round robin renders one face a frame: not current right after the move, each frame no
    // further from current than the one before, current after six.
    EXPECT_GT(meanDifference(robin[1], every[1], mask), 0.3);
    for (int i = 2; i <= 6; ++i)
        EXPECT_LE(meanDifference(robin[i], every[1], mask), meanDifference(robin[i - 1], every[1], mask) + 0.05)
            << "round_robin moves towards current, frame " << i;
    EXPECT_LT(meanDifference(robin[6], every[1], mask), 0.05);
}

TEST(Probes, SixPassAndLayeredCapturesGiveTheSameImage) {
    json s = updateScene("every_frame");
    s["objects"].push_back({{"name", "gold"}, {"shape", "sphere"}, {"radius", 0.3},
                            {"transform", {{"translate", {-1.2, 0.5, -0.8}}}},
                            {"material", {{"color", {1, 0.8, 0.3}}, {"metallic", 1}, {"roughness", 0.3}}}});
    s["lights"].push_back({{"type", "point"}, {"position", {0, 2, 1}}, {"intensity", 6}});
    const Image six = render(s.dump(), kW, kH, {"render.probe_mode=\"six_pass\""});
    const Image layered = render(s.dump(), kW, kH, {"render.probe_mode=\"layered\""});
    EXPECT_LT(meanDifference(six, layered), 0.5);
    int max_difference = 0;
    for (std::size_t i = 0; i < six.rgba.size(); ++i)
        max_difference = std::max(max_difference, std::abs(int(six.rgba[i]) - int(layered.rgba[i])));
    EXPECT_LE(max_difference, 24);
}

TEST(Probes, ProbesSwitchOffToTheEnvironment) {
    json s = updateScene("every_frame");
    const Scene scene = parse(s.dump());
    const std::vector<bool> mask = ballMask(scene);
    const Image with = render(scene, kW, kH);
    const Image without = render(s.dump(), kW, kH, {"render.probes=false"});
    // Without probes the chrome ball reflects the black environment colour.
    EXPECT_GT(meanDifference(with, without, mask), 20.0);
    std::size_t dark = 0, ball = 0;
    for (std::size_t p = 0; p < mask.size(); ++p)
        if (mask[p]) ++ball, dark += without.rgba[p * 4] + without.rgba[p * 4 + 1] + without.rgba[p * 4 + 2] < 30 ? 1 : 0;
    EXPECT_GT(double(dark) / ball, 0.9);
}

}  // namespace
}  // namespace speculum::test
