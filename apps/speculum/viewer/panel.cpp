// The Dear ImGui panel.
#include "viewer/panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <epoxy/gl.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "speculum/error.hpp"
#include "viewer/settings.hpp"
#include "viewer/window.hpp"

namespace speculum::viewer {

namespace {

constexpr std::size_t kHistory = 240;

// Draws the widget for one setting over a copy of its value; true when the user changed it.
bool widget(const Setting& s) {
    const char* label = s.label.c_str();
    if (auto* b = std::get_if<bool*>(&s.value)) return ImGui::Checkbox(label, *b);
    if (auto* i = std::get_if<int*>(&s.value)) {
        if (const std::span<const schema::IntValue> values = intChoices(s); !values.empty()) {
            // A fixed set of values (msaa), labelled as the schema names them.
            std::vector<std::string> names;
            std::vector<const char*> items;
            int current = 0;
            for (std::size_t k = 0; k < values.size(); ++k) {
                names.emplace_back(values[k].label);
                if (values[k].value == **i) current = int(k);
            }
            for (const std::string& n : names) items.push_back(n.c_str());
            if (!ImGui::Combo(label, &current, items.data(), int(items.size()))) return false;
            **i = values[std::size_t(current)].value;
            return true;
        }
        if (s.widget == Widget::Choice) {
            // Powers of two (a probe's face size); a size from the file that is not one shows as is.
            bool changed = false;
            if (ImGui::BeginCombo(label, std::to_string(**i).c_str())) {
                for (int n = 16; n <= 1024; n *= 2) {
                    if (ImGui::Selectable(std::to_string(n).c_str(), n == **i) && n != **i) {
                        **i = n;
                        changed = true;
                    }
                }
                ImGui::EndCombo();
            }
            return changed;
        }
        return ImGui::SliderInt(label, *i, int(s.min), int(s.max));
    }
    if (auto* f = std::get_if<float*>(&s.value)) {
        if (s.widget == Widget::Choice) {
            // A texture mirror's resolution scale: 1, 1/2, 1/4; another value from the file shows as is.
            constexpr const char* kLabels[] = {"1 (full)", "1/2", "1/4"};
            char current[32];
            std::snprintf(current, sizeof current, "%g", double(**f));
            const char* preview = current;
            for (std::size_t k = 0; k < std::size(kResolutionScales); ++k)
                if (kResolutionScales[k] == **f) preview = kLabels[k];
            bool changed = false;
            if (ImGui::BeginCombo(label, preview)) {
                for (std::size_t k = 0; k < std::size(kResolutionScales); ++k) {
                    if (ImGui::Selectable(kLabels[k], kResolutionScales[k] == **f) && kResolutionScales[k] != **f) {
                        **f = kResolutionScales[k];
                        changed = true;
                    }
                }
                ImGui::EndCombo();
            }
            return changed;
        }
        if (s.widget == Widget::Slider) return ImGui::SliderFloat(label, *f, s.min, s.max);
        return ImGui::DragFloat(label, *f, 0.01f, s.min, s.max);
    }
    if (auto* v = std::get_if<glm::vec3*>(&s.value)) {
        if (s.widget == Widget::Color) return ImGui::ColorEdit3(label, &(*v)->x);
        const float speed = s.key.ends_with(".rotate") ? 0.5f : 0.01f;
        return ImGui::DragFloat3(label, &(*v)->x, speed, s.min, s.max, "%.3f");
    }
    // An enum: a combo over its named values.
    const std::vector<std::string> labels = choiceLabels(s);
    std::vector<const char*> items;
    for (const std::string& l : labels) items.push_back(l.c_str());
    int current = choiceIndex(s);
    if (!ImGui::Combo(label, &current, items.data(), int(items.size()))) return false;
    setChoiceIndex(s, current);
    return true;
}

ImTextureID textureId(const PanelTexture& t) { return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(t.id())); }

// An image scaled to the window's width (at most `max_scale` times its size).
void showTexture(const PanelTexture& t, float max_scale = 2.0f) {
    if (t.empty()) {
        ImGui::TextDisabled("(waiting for the first picture)");
        return;
    }
    const float scale = std::min(max_scale, ImGui::GetContentRegionAvail().x / float(t.width()));
    ImGui::Image(textureId(t), ImVec2(float(t.width()) * scale, float(t.height()) * scale));
}

}  // namespace

PanelTexture::~PanelTexture() {
    if (id_) glDeleteTextures(1, &id_);
}

PanelTexture::PanelTexture(PanelTexture&& other) noexcept
    : id_(std::exchange(other.id_, 0u)), width_(std::exchange(other.width_, 0)), height_(std::exchange(other.height_, 0)) {}

PanelTexture& PanelTexture::operator=(PanelTexture&& other) noexcept {
    if (this != &other) {
        if (id_) glDeleteTextures(1, &id_);
        id_ = std::exchange(other.id_, 0u);
        width_ = std::exchange(other.width_, 0);
        height_ = std::exchange(other.height_, 0);
    }
    return *this;
}

void PanelTexture::upload(const Image& image) {
    if (image.width <= 0 || image.height <= 0) return;
    if (id_ && (image.width != width_ || image.height != height_)) *this = PanelTexture();  // storage is immutable
    if (!id_) {
        glCreateTextures(GL_TEXTURE_2D, 1, &id_);
        glTextureStorage2D(id_, 1, GL_RGBA8, image.width, image.height);
        glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTextureParameteri(id_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTextureParameteri(id_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        width_ = image.width;
        height_ = image.height;
    }
    // Row 0 (the top) at t = 0, where ImGui's default uv (0, 0) samples: it shows upright.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(id_, 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
}

Panel::Panel(Window& window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working directory
    ImGui::StyleColorsDark();
    ImGui::GetStyle().Alpha = 0.95f;
    ImGui_ImplGlfw_InitForOpenGL(window.handle(), /* install_callbacks= */ true);
    ImGui_ImplOpenGL3_Init("#version 450 core");
}

Panel::~Panel() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

bool Panel::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool Panel::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

void Panel::recordFrame(double frame_ms, const FrameStats& stats) {
    frame_ms_.push_back(float(frame_ms));
    if (frame_ms_.size() > kHistory) frame_ms_.pop_front();
    stats_ = stats;
    for (const PassTime& p : stats.pass_times) {
        auto it = std::find_if(pass_avg_.begin(), pass_avg_.end(), [&](const auto& a) { return a.first == p.name; });
        if (it == pass_avg_.end()) pass_avg_.emplace_back(p.name, p.ms);
        else it->second = 0.9 * it->second + 0.1 * p.ms;
    }
}

void Panel::edit(Session& session, const std::string& key, const nlohmann::json& value) {
    try {
        session.set(key, value);
        edit_error_.clear();
    } catch (const Error& e) {
        edit_error_ = e.what();
    }
}

PanelRequests Panel::draw(Session& session, const std::string& renderer_name, const std::string& status,
                          bool visible, const DebugImages& debug) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    PanelRequests requests;

    // A load error shows even with the panel hidden: the scene on screen is the previous one.
    if (!session.loadError().empty()) {
        const ImGuiViewport* vp = ImGui::GetMainViewport();
        ImGui::SetNextWindowPos(ImVec2(vp->Size.x * 0.5f, vp->Size.y - 10.0f), ImGuiCond_Always, ImVec2(0.5f, 1.0f));
        ImGui::SetNextWindowSizeConstraints(ImVec2(200, 0), ImVec2(vp->Size.x - 20.0f, vp->Size.y * 0.5f));
        ImGui::Begin("Scene error", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse);
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
        ImGui::PushTextWrapPos(vp->Size.x - 40.0f);
        ImGui::TextUnformatted(session.loadError().c_str());
        ImGui::PopTextWrapPos();
        ImGui::PopStyleColor();
        ImGui::TextDisabled("Showing the last scene that loaded. Fix the file and it reloads.");
        ImGui::End();
    }

    if (visible) {
        ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowSize(ImVec2(360, ImGui::GetMainViewport()->Size.y - 16.0f), ImGuiCond_FirstUseEver);
        ImGui::Begin("Speculum");
        const float fps = frame_ms_.empty() || frame_ms_.back() <= 0.0f ? 0.0f : 1000.0f / frame_ms_.back();
        ImGui::Text("%.1f fps  %.2f ms", double(fps), frame_ms_.empty() ? 0.0 : double(frame_ms_.back()));
        ImGui::TextDisabled("%s", renderer_name.c_str());
        if (ImGui::CollapsingHeader("Frame", ImGuiTreeNodeFlags_DefaultOpen)) drawTiming(requests);
        if (ImGui::CollapsingHeader("Time", ImGuiTreeNodeFlags_DefaultOpen)) drawTime(session);
        if (ImGui::CollapsingHeader("Render", ImGuiTreeNodeFlags_DefaultOpen)) drawRender(session);
        // An object selected outside the panel (a click in the view, a script's select) scrolls its
        // settings into view; one picked in the panel's own list does not move the list away.
        const bool scroll_to_selection = session.selected() >= 0 && session.selected() != selection_seen_;
        if (scroll_to_selection) ImGui::SetScrollHereY(0.0f);
        // (From the third frame: before it, the window's content size is not known and ImGui
        // clamps the scroll to 0.)
        if (ImGui::GetFrameCount() > 2) selection_seen_ = session.selected();
        if (ImGui::CollapsingHeader("Objects", ImGuiTreeNodeFlags_DefaultOpen))
            drawObjects(session, requests, scroll_to_selection);
        if (ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen)) drawCamera(session, requests);
        if (ImGui::CollapsingHeader("Debug", ImGuiTreeNodeFlags_DefaultOpen)) drawDebug(session);
        if (ImGui::CollapsingHeader("Files")) drawFiles(session, requests);
        if (!edit_error_.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", edit_error_.c_str());
        if (!status.empty()) ImGui::TextDisabled("%s", status.c_str());
        ImGui::End();
        drawDebugWindows(debug);
    }
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    return requests;
}

void Panel::drawRender(Session& session) {
    RenderOptions copy = session.scene().render;
    for (const Setting& s : renderSettings(copy))
        if (widget(s)) edit(session, s.key, settingValue(s));
}

void Panel::drawObjects(Session& session, PanelRequests& requests, bool scroll_to_selection) {
    const Scene& scene = session.scene();
    if (ImGui::BeginListBox("##objects", ImVec2(-1, 5 * ImGui::GetTextLineHeightWithSpacing()))) {
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
            const Object& o = scene.objects[i];
            const std::string label = o.name + (o.mirror ? "  [mirror]" : "");
            if (scroll_to_selection && session.selected() == int(i)) ImGui::SetScrollHereY(0.5f);
            if (ImGui::Selectable(label.c_str(), session.selected() == int(i))) {
                session.select(session.selected() == int(i) ? -1 : int(i));
                selection_seen_ = session.selected();
            }
        }
        ImGui::EndListBox();
    }
    const Object* selected = session.selectedObject();
    if (!selected) {
        ImGui::TextDisabled("Click an object or pick it above.");
        return;
    }
    const std::string prefix = "objects." + selected->name;
    Object copy = *selected;
    ImGui::PushID(selected->name.c_str());
    // An animated object's transform keys are its pose at time 0 (as in the file).
    if (copy.animation) ImGui::TextDisabled("animated: transform at time 0");
    for (const Setting& s : transformSettings(copy.animation ? copy.rest_transform : copy.transform,
                                              prefix + ".transform"))
        if (widget(s)) edit(session, s.key, settingValue(s));
    if (copy.mirror) {
        ImGui::Separator();
        ImGui::TextUnformatted("mirror");
        const bool stencil = copy.mirror->method != MirrorMethod::Texture;
        for (const Setting& s : mirrorSettings(*copy.mirror, prefix + ".mirror")) {
            // As the loader: blur, bend, scale and margin need the texture method.
            const bool disabled = stencil && needsTextureMethod(s);
            ImGui::BeginDisabled(disabled);
            if (widget(s)) edit(session, s.key, settingValue(s));
            ImGui::EndDisabled();
            if (disabled && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
                ImGui::SetTooltip("needs method \"texture\": a stencil mirror draws its reflection in place,\n"
                                  "sharp and unbent, at the screen's resolution");
        }
        const Plane p = selected->worldMirrorPlane();
        ImGui::TextDisabled("plane: n = (%.3f, %.3f, %.3f), d = %.3f", double(p.normal.x), double(p.normal.y),
                            double(p.normal.z), double(p.equation().w));
    }
    if (copy.probe) drawProbe(session, *selected, prefix + ".probe");
    ImGui::PopID();
    if (ImGui::Button("Frame (F)")) requests.frame_selected = true;
}

void Panel::drawProbe(Session& session, const Object& object, const std::string& prefix) {
    ImGui::Separator();
    ImGui::TextUnformatted("probe");
    Probe copy = *object.probe;
    for (const Setting& s : probeSettings(copy, prefix)) {
        // The box's corners only while box projection is on.
        if (!copy.box_projection && s.key.find(".box_projection.") != std::string::npos) continue;
        if (widget(s)) edit(session, s.key, settingValue(s));
    }
    const glm::vec3 c = session.scene().worldCentre(object);
    ImGui::TextDisabled("at (%.3f, %.3f, %.3f)", double(c.x), double(c.y), double(c.z));
    if (!show_probe_maps && ImGui::SmallButton("Show cube maps")) show_probe_maps = true;
}

void Panel::drawDebug(Session& session) {
    // render.debug_view, every view the schema names (the Render section shows the same setting).
    RenderOptions copy = session.scene().render;
    for (const Setting& s : renderSettings(copy)) {
        if (s.key != "render.debug_view") continue;
        Setting view = s;
        view.label = "view";
        if (widget(view)) edit(session, view.key, settingValue(view));
    }
    const char* help = nullptr;
    switch (copy.debug_view) {
        case DebugView::None: break;
        case DebugView::StencilLevels:
            help = "Each pixel's deepest reflection level: 1 green, 2 blue, 3 yellow, 4 magenta, ...\n"
                   "While on, objects in front of a mirror are hidden where they cover it.";
            break;
        case DebugView::ReflectedFrusta:
            help = "Each reflected camera's frustum through its mirror, as lines in its level's colour.";
            break;
        case DebugView::ReflectionTexture:
            help = "Texture mirrors show their reflection texture alone: no surface, no tint.\n"
                   "Stencil mirrors draw as usual.";
            break;
        case DebugView::BlurRadius:
            help = "Texture mirrors show their blur radius: black 0, blue, green, yellow, white 48 texels.\n"
                   "Distance blur: small where a reflected object touches the plane.";
            break;
        case DebugView::ReflectionSource:
            help = "Which reflection answered each pixel, with render.ssr on: magenta planar mirror,\n"
                   "green SSR (by its confidence), orange probe, blue environment, grey unlit, dark grey sky.";
            break;
    }
    if (help) {
        ImGui::SameLine();
        ImGui::TextDisabled("(?)");
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", help);
    }
    ImGui::Checkbox("probe cube maps", &show_probe_maps);
    ImGui::Checkbox("clip plane on | off", &show_clip_compare);
}

void Panel::drawDebugWindows(const DebugImages& debug) {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    if (show_probe_maps) {
        ImGui::SetNextWindowPos(ImVec2(vp->Size.x - 8.0f, 8.0f), ImGuiCond_FirstUseEver, ImVec2(1.0f, 0.0f));
        ImGui::SetNextWindowSize(ImVec2(420, 0), ImGuiCond_FirstUseEver);
        if (ImGui::Begin("Probe cube maps", &show_probe_maps)) {
            if (debug.probes.empty()) ImGui::TextDisabled("No probe in this scene (or render.probes is off).");
            for (const DebugImages::Probe& p : debug.probes) {
                ImGui::Text("%s  (%d px a face)", p.object.c_str(), p.resolution);
                showTexture(p.cross);
            }
            ImGui::TextDisabled("+Y above; -X +Z +X -Z; -Y below. Refreshed 4 times a second.");
        }
        ImGui::End();
    }
    if (show_clip_compare) {
        ImGui::SetNextWindowPos(ImVec2(vp->Size.x - 8.0f, vp->Size.y - 8.0f), ImGuiCond_FirstUseEver, ImVec2(1.0f, 1.0f));
        ImGui::SetNextWindowSize(ImVec2(std::min(720.0f, vp->Size.x * 0.6f), 0), ImGuiCond_FirstUseEver);
        if (ImGui::Begin("Clip plane on | off", &show_clip_compare)) {
            if (ImGui::BeginTable("clip", 2)) {
                ImGui::TableNextColumn();
                ImGui::TextUnformatted("render.clip_plane = true");
                showTexture(debug.clip_on);
                ImGui::TableNextColumn();
                ImGui::TextUnformatted("render.clip_plane = false");
                showTexture(debug.clip_off);
                ImGui::EndTable();
            }
            ImGui::TextDisabled("Half-size renders of the current view, refreshed 4 times a second.");
        }
        ImGui::End();
    }
}

void Panel::drawCamera(Session& session, PanelRequests& requests) {
    CameraController& controller = session.camera();
    bool fly = controller.flyMode();
    if (ImGui::Checkbox("fly mode (Tab)", &fly)) controller.setFlyMode(fly);
    ImGui::SameLine();
    if (ImGui::Button("Reset (R)")) requests.reset_camera = true;
    Camera copy = controller.camera();
    for (const Setting& s : cameraSettings(copy))
        if (widget(s)) edit(session, s.key, settingValue(s));
    const std::string snippet = cameraJson(controller.camera());
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s", snippet.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("Copy camera JSON")) ImGui::SetClipboardText(snippet.c_str());
}

void Panel::drawTiming(PanelRequests& requests) {
    std::vector<float> samples(frame_ms_.begin(), frame_ms_.end());
    float top = 1.0f;
    for (float s : samples) top = std::max(top, s);
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "frame ms (max %.1f)", double(top));
    // ImGui's plot needs two samples (with fewer, 1.86 divides by zero).
    if (samples.size() >= 2)
        ImGui::PlotLines("##frame", samples.data(), int(samples.size()), 0, overlay, 0.0f, top * 1.1f,
                         ImVec2(ImGui::GetContentRegionAvail().x, 60));
    else
        ImGui::Dummy(ImVec2(1, 60));
    if (ImGui::Checkbox("time passes", &time_passes)) requests.timer_changed = true;
    if (time_passes && ImGui::BeginTable("passes", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
        ImGui::TableSetupColumn("pass");
        ImGui::TableSetupColumn("ms");
        ImGui::TableSetupColumn("avg");
        ImGui::TableHeadersRow();
        for (const PassTime& p : stats_.pass_times) {
            double avg = p.ms;
            for (const auto& a : pass_avg_)
                if (a.first == p.name) avg = a.second;
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(p.name.c_str());
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", p.ms);
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", avg);
        }
        ImGui::EndTable();
    }
    ImGui::Text("passes %d   draw calls %d", stats_.passes, stats_.draw_calls);
    ImGui::Text("triangles %lld (%lld culled)", stats_.triangles, stats_.culled_triangles);
    ImGui::Text("objects culled %d   mirrors %d", stats_.culled_objects, stats_.mirrors_drawn);
    if (ImGui::Button("Screenshot (P)")) requests.screenshot = true;
}

void Panel::drawTime(Session& session) {
    ImGui::BeginDisabled(scripted_time);
    if (ImGui::Button(session.playing() ? "Pause (Space)" : "Play (Space)")) session.setPlaying(!session.playing());
    ImGui::EndDisabled();
    ImGui::SameLine();
    // Scrubbing pauses, as the script's `time` does. The range grows by minutes as time passes.
    float t = float(session.time());
    const float top = 60.0f * std::max(1.0f, std::ceil(t / 60.0f));
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::SliderFloat("##time", &t, 0.0f, top, "%.2f s")) {
        session.setPlaying(false);
        session.setTime(std::max(0.0, double(t)));
    }
    ImGui::PushTextWrapPos(0.0f);
    if (!session.animated()) ImGui::TextDisabled("No object in this scene has an animate block.");
    if (scripted_time) ImGui::TextDisabled("Scripted run: only the script's time lines move it.");
    ImGui::PopTextWrapPos();
}

void Panel::drawFiles(Session& session, PanelRequests& requests) {
    if (session.sceneFile().empty()) {
        ImGui::TextDisabled("built-in default scene (not watched)");
    } else {
        for (const std::string& f : session.watcher().files()) ImGui::TextUnformatted(f.c_str());
        if (ImGui::Button("Reload (F5)")) requests.reload = true;
        ImGui::SameLine();
        ImGui::TextDisabled("reloads: %d", session.reloadAttempts());
    }
    ImGui::TextDisabled("Drop a .glb, .gltf or .obj on the window to add it.");
}

}  // namespace speculum::viewer
