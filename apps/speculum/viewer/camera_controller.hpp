// The viewer's camera: orbit, pan, zoom and fly, as math on a speculum::Camera with no GL and no
// window, so that mouse input, scripted input and unit tests drive the same code.
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "speculum/scene.hpp"

namespace speculum::viewer {

// What moves the camera, in window units: pixels for drags, notches for the wheel.
struct CameraTuning {
    float orbit_rad_per_px = 0.005f;   // drag across 1257 px: one turn
    float look_rad_per_px = 0.003f;    // fly mode mouse look
    float zoom_per_notch = 0.88f;      // distance factor per wheel notch towards the target
    float fly_speed = 2.5f;            // metres per second; shift multiplies by fast_factor
    float fast_factor = 4.0f;
    float min_distance = 0.05f;
    float max_pitch_rad = 1.553f;      // 89 degrees: never look straight up or down
};

// Which way the held fly keys push, each -1, 0 or +1 (forward = W - S, right = D - A, up = E - Q).
struct FlyInput {
    int forward = 0;
    int right = 0;
    int up = 0;
    bool fast = false;
};

// The camera as a target, a distance and two angles about the world's +Y axis:
//   position = target + distance · (cos(pitch)·sin(yaw), sin(pitch), cos(pitch)·cos(yaw)).
// Orbit turns about the target, fly looks about the position; pan and fly moves carry both.
class CameraController {
public:
    explicit CameraController(const Camera& home = Camera{}, CameraTuning tuning = {});

    // The camera that the scene's own values give; reset() returns to it.
    void setHome(const Camera& home);
    // Puts the camera at `camera` (from a scene file or the panel) without changing home.
    void setCamera(const Camera& camera);
    void reset();

    void orbit(float dx_px, float dy_px);
    // Moves target and eye in the view plane so that the point under the cursor follows it, for a
    // viewport `viewport_height_px` tall.
    void pan(float dx_px, float dy_px, float viewport_height_px);
    void zoom(float notches);
    // Fly mode: look turns about the eye; move goes along the view, `seconds` of travel.
    void look(float dx_px, float dy_px);
    void fly(const FlyInput& input, float seconds);

    // Looks at a world-space box from the current direction, from far enough that a sphere
    // around it fills the vertical field of view.
    void frame(const Aabb& world_box);

    bool flyMode() const { return fly_mode_; }
    void setFlyMode(bool on) { fly_mode_ = on; }

    // The camera to render. Until something moves it, exactly the camera it was given (no round
    // trip through angles), so that an untouched viewer matches a headless render bit for bit.
    Camera camera() const;

    glm::vec3 target() const { return target_; }
    float distance() const { return distance_; }
    float yaw() const { return yaw_; }
    float pitch() const { return pitch_; }
    // Unit vector from the eye towards the target.
    glm::vec3 forward() const;
    glm::vec3 right() const;
    const CameraTuning& tuning() const { return tuning_; }

private:
    void fromCamera(const Camera& camera);
    glm::vec3 offset() const;  // target → eye

    CameraTuning tuning_;
    Camera home_;
    Camera given_;      // the camera last set, returned as is while untouched
    bool moved_ = false;
    bool fly_mode_ = false;
    glm::vec3 target_{0.0f};
    float distance_ = 1.0f;
    float yaw_ = 0.0f;
    float pitch_ = 0.0f;
};

// The bounds of a box placed by `model`: the eight corners transformed, bounded again.
Aabb transformBox(const Aabb& box, const glm::mat4& model);

// A ray from the eye through a pixel (x right, y down, window pixels) of a width × height view.
struct Ray {
    glm::vec3 origin;
    glm::vec3 direction;  // unit
};
Ray rayThroughPixel(const Camera& camera, int width, int height, glm::vec2 pixel);
// Distance along `ray` to the object-space box placed by `model` (slab test in object space),
// nullopt when it misses.
std::optional<float> intersect(const Ray& ray, const Aabb& box, const glm::mat4& model);

}  // namespace speculum::viewer
