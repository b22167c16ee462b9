// Orbit, pan, zoom and fly camera math (no GL).
#include "viewer/camera_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

namespace speculum::viewer {

CameraController::CameraController(const Camera& home, CameraTuning tuning) : tuning_(tuning) {
    setHome(home);
    reset();
}

void CameraController::setHome(const Camera& home) { home_ = home; }

void CameraController::setCamera(const Camera& camera) {
    given_ = camera;
    moved_ = false;
    fromCamera(camera);
}

void CameraController::reset() { setCamera(home_); }

void CameraController::fromCamera(const Camera& camera) {
    target_ = camera.target;
    glm::vec3 d = camera.position - camera.target;
    distance_ = std::max(glm::length(d), tuning_.min_distance);
    d = glm::length(d) > 0.0f ? d / glm::length(d) : glm::vec3(0.0f, 0.0f, 1.0f);
    pitch_ = std::asin(std::clamp(d.y, -1.0f, 1.0f));
    yaw_ = std::atan2(d.x, d.z);
}

glm::vec3 CameraController::offset() const {
    return distance_ * glm::vec3(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_), std::cos(pitch_) * std::cos(yaw_));
}

glm::vec3 CameraController::forward() const { return -glm::normalize(offset()); }

glm::vec3 CameraController::right() const {
    // Horizontal, so that it stays defined looking straight down.
    return {std::cos(yaw_), 0.0f, -std::sin(yaw_)};
}

void CameraController::orbit(float dx_px, float dy_px) {
    // Dragging right turns the eye to the left around the target: the scene follows the cursor.
    yaw_ -= dx_px * tuning_.orbit_rad_per_px;
    pitch_ = std::clamp(pitch_ + dy_px * tuning_.orbit_rad_per_px, -tuning_.max_pitch_rad, tuning_.max_pitch_rad);
    moved_ = true;
}

void CameraController::pan(float dx_px, float dy_px, float viewport_height_px) {
    // At the target's depth, one pixel spans 2·d·tan(fov/2) / height metres.
    const float fov = glm::radians(given_.fov_y_deg);
    const float metres_per_px = 2.0f * distance_ * std::tan(fov * 0.5f) / std::max(viewport_height_px, 1.0f);
    const glm::vec3 up = glm::normalize(glm::cross(right(), forward()));
    target_ += (-dx_px * right() + dy_px * up) * metres_per_px;
    moved_ = true;
}

void CameraController::zoom(float notches) {
    distance_ = std::max(distance_ * std::pow(tuning_.zoom_per_notch, notches), tuning_.min_distance);
    moved_ = true;
}

void CameraController::look(float dx_px, float dy_px) {
    // Turn about the eye: keep it where it is and move the target around it.
    const glm::vec3 eye = target_ + offset();
    yaw_ -= dx_px * tuning_.look_rad_per_px;
    pitch_ = std::clamp(pitch_ + dy_px * tuning_.look_rad_per_px, -tuning_.max_pitch_rad, tuning_.max_pitch_rad);
    target_ = eye - offset();
    moved_ = true;
}

void CameraController::fly(const FlyInput& input, float seconds) {
    if (input.forward == 0 && input.right == 0 && input.up == 0) return;
    const float speed = tuning_.fly_speed * (input.fast ? tuning_.fast_factor : 1.0f);
    const glm::vec3 step = float(input.forward) * forward() + float(input.right) * right() +
                           float(input.up) * glm::vec3(0.0f, 1.0f, 0.0f);
    target_ += step * speed * seconds;
    moved_ = true;
}

void CameraController::frame(const Aabb& world_box) {
    if (world_box.empty()) return;
    const glm::vec3 centre = 0.5f * (world_box.min + world_box.max);
    const float radius = std::max(0.5f * glm::length(world_box.max - world_box.min), 1e-3f);
    // A sphere of radius r fills a vertical field of view θ from r / sin(θ/2); 10% margin.
    const float half_fov = glm::radians(given_.fov_y_deg) * 0.5f;
    target_ = centre;
    distance_ = std::max(1.1f * radius / std::sin(half_fov), tuning_.min_distance);
    moved_ = true;
}

Camera CameraController::camera() const {
    if (!moved_) return given_;
    Camera c = given_;
    c.target = target_;
    c.position = target_ + offset();
    c.up = {0.0f, 1.0f, 0.0f};
    return c;
}

Aabb transformBox(const Aabb& box, const glm::mat4& model) {
    Aabb out;
    if (box.empty()) return out;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner{(i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y,
                               (i & 4) ? box.max.z : box.min.z};
        out.extend(glm::vec3(model * glm::vec4(corner, 1.0f)));
    }
    return out;
}

Ray rayThroughPixel(const Camera& camera, int width, int height, glm::vec2 pixel) {
    const float aspect = float(width) / float(std::max(height, 1));
    const glm::mat4 view = glm::lookAt(camera.position, camera.target, camera.up);
    const glm::mat4 proj = glm::perspective(glm::radians(camera.fov_y_deg), aspect, camera.near, camera.far);
    const glm::mat4 inv = glm::inverse(proj * view);
    // Pixel to normalised device coordinates: y down in the window, up in NDC.
    const glm::vec2 ndc{2.0f * pixel.x / float(width) - 1.0f, 1.0f - 2.0f * pixel.y / float(height)};
    glm::vec4 far_point = inv * glm::vec4(ndc, 1.0f, 1.0f);
    far_point /= far_point.w;
    return {camera.position, glm::normalize(glm::vec3(far_point) - camera.position)};
}

std::optional<float> intersect(const Ray& ray, const Aabb& box, const glm::mat4& model) {
    if (box.empty()) return std::nullopt;
    // Slab test in object space; the parameter t is the same in both spaces because the
    // direction is transformed without normalising.
    const glm::mat4 inv = glm::inverse(model);
    const glm::vec3 o = glm::vec3(inv * glm::vec4(ray.origin, 1.0f));
    const glm::vec3 d = glm::vec3(inv * glm::vec4(ray.direction, 0.0f));
    float t0 = 0.0f, t1 = std::numeric_limits<float>::max();
    for (int a = 0; a < 3; ++a) {
        // Flat boxes (a quad) get a small thickness so that they can be hit.
        const float lo = box.min[a] - 1e-4f, hi = box.max[a] + 1e-4f;
        if (std::abs(d[a]) < 1e-12f) {
            if (o[a] < lo || o[a] > hi) return std::nullopt;
            continue;
        }
        float ta = (lo - o[a]) / d[a], tb = (hi - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return std::nullopt;
    }
    return t0;
}

}  // namespace speculum::viewer
