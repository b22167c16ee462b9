// Which prefiltered levels a probe's object can sample, so that only those are computed.
#include <gtest/gtest.h>

#include "render/probe_pass.hpp"

namespace speculum {
namespace {

Object withMaterials(std::initializer_list<Material> materials) {
    Object o;
    for (const Material& m : materials) o.parts.push_back({0, glm::mat4(1.0f), m});
    return o;
}

Material material(float metallic, float roughness) {
    Material m;
    m.metallic = metallic;
    m.roughness = roughness;
    return m;
}

TEST(ProbeLevels, AMirrorNeedsOnlyTheSharpLevel) {
    EXPECT_EQ(levelsNeeded(withMaterials({material(1, 0)}), 6), 0b000001u);
}

TEST(ProbeLevels, RoughnessReachesItsLevelAndTheNextForTheTrilinearBlend) {
    // Six levels: roughness 0.3 samples LOD 1.5, between levels 1 and 2.
    EXPECT_EQ(levelsNeeded(withMaterials({material(1, 0.3f)}), 6), 0b000111u);
    // Exactly on level 2 (0.4 · 5 = 2): no need for level 3.
    EXPECT_EQ(levelsNeeded(withMaterials({material(1, 0.4f)}), 6), 0b000111u);
    EXPECT_EQ(levelsNeeded(withMaterials({material(1, 1.0f)}), 6), 0b111111u);
}

TEST(ProbeLevels, ADiffusePartNeedsTheRoughestLevelForIrradiance) {
    EXPECT_EQ(levelsNeeded(withMaterials({material(0, 0.1f)}), 6), 0b100011u);
    Material textured = material(1, 0);
    textured.metallic_roughness_texture = 0;  // may lower metallic below 1
    EXPECT_EQ(levelsNeeded(withMaterials({textured}), 6), 0b100001u);
    // The roughest of several parts decides; unlit parts sample nothing.
    Material unlit = material(0, 1);
    unlit.unlit = true;
    EXPECT_EQ(levelsNeeded(withMaterials({material(1, 0), material(1, 0.2f), unlit}), 6), 0b000011u);
}

}  // namespace
}  // namespace speculum
