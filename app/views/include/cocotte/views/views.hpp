// The views of Cocotte Studio: functions that only add to an ImDrawList, shared by the studio
// window and `cocotte render`, plus the data they need, prepared outside the draw calls.
#pragma once

#include <imgui.h>

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <cocotte/dataset.hpp>
#include <cocotte/ids.hpp>
#include <cocotte/model.hpp>
#include <cocotte/run/learned_run.hpp>
#include <cocotte/run/skills.hpp>
#include <cocotte/scenes/scene.hpp>
#include <cocotte/timeline.hpp>
#include <cocotte/trace.hpp>

namespace cocotte::views {

// A screen rectangle in pixels (ImGui coordinates: y grows downwards).
struct Rect {
    ImVec2 min;
    ImVec2 max;
    float width() const { return max.x - min.x; }
    float height() const { return max.y - min.y; }
    bool contains(ImVec2 p) const {
        return p.x >= min.x && p.x < max.x && p.y >= min.y && p.y < max.y;
    }
};

// ---- Settings of the views ----------------------------------------------------------------

enum class Projection {
    result_vs_input,  // x: one input, y: one output of the group
    two_inputs,       // x, y: two inputs; the output is the points' fill (light to dark)
};

struct DataViewSettings {
    Projection projection = Projection::result_vs_input;
    std::size_t input_x = 0;  // index into Dataset::input_names
    std::size_t input_y = 1;  // two_inputs only
    std::size_t output = 0;   // dimension within the group (index into OutputGroup::outputs)
    bool show_models = true;
    bool show_domains = true;
    bool show_legend = true;
};

// The x axis that shows the story of output `dimension` of `group`: the input most of the final
// models depend on; ties go to the input whose models are more complex (more of a curve to see
// along it), then hold more points, then to the first.
std::size_t default_input_x(const Model& model, std::size_t group, std::size_t dimension);

// How the captions explain a step. `plain` ("class" on command lines and in settings): plain
// words for a class ("Sets of 5 and 3 points still fit one straight line in x_actuator
// together, so they merge"); `detail`: the numbers the learner compared (distance, complexities
// and budgets per output).
enum class Explanation { plain, detail };
// "class", "detail": the names command lines and settings use, in that order.
const std::vector<std::string>& explanation_names();
std::optional<Explanation> parse_explanation(std::string_view name);
const std::string& explanation_name(Explanation explanation);

struct ViewSettings {
    DataViewSettings data;
    bool captions = true;  // the explanation line, in layouts that have room for it
    // The point the user pinned (a click in the studio): the inspector shows its set at every
    // step until it is unpinned. Empty: the inspector shows the set the step's explanation
    // names (inspected_set below).
    std::optional<PointIndex> pinned_point;
    // Plain words by default: the captions are read by a class; the detail line is for people
    // who know the algorithm, and one option away.
    Explanation explanation = Explanation::plain;
};

// ---- Replays ----------------------------------------------------------------------------

// The experiment's last pose stays on screen this long before the replay starts again: the
// result is what the viewer came to see, and a loop that jumps back at once hides it.
inline constexpr double kReplayHoldSeconds = 1.0;
// The frame shown `time` seconds into the replay on its own clock: the frames play, the last
// holds for kReplayHoldSeconds, and the replay loops. A negative time shows the first frame;
// null when the replay has no frames.
const scenes::ReplayFrame* replay_pose_at(const scenes::Replay& replay, double time);

// The replay speeds offered (the studio's combo, `--replay-speed` of the studio and of `cocotte
// render`): slower ones to watch the push and the fall, 2x to skim many experiments.
const std::vector<double>& replay_speeds();
// The experiment at the speed Box2D simulated it.
inline constexpr double kDefaultReplaySpeed = 1.0;
bool is_replay_speed(double speed);
// "0.25x", "0.5x", "1x", "2x".
std::string replay_speed_name(double speed);
// Every offered speed's name, for messages: "0.25x, 0.5x, 1x, 2x".
std::string replay_speed_list();
// An offered speed from a command line: "0.5" or "0.5x"; empty for anything else.
std::optional<double> parse_replay_speed(std::string_view text);

// ---- What a frame drew, for the studio and for layout tests -------------------------------

// A box a view drew: its panel (parent empty), or something inside a panel (its title, the step
// badge, the legend, the plot, a tick label), named "<panel>.<part>" with the panel as parent.
struct DrawnBox {
    std::string name;
    std::string parent;
    Rect rect;
};
// Text shortened with "..." to fit: where it is, and what it says in full (the studio shows it
// as a tooltip under the pointer).
struct ShortenedText {
    Rect rect;
    std::string full;
};
struct DrawRecord {
    std::vector<DrawnBox> boxes;
    std::vector<ShortenedText> shortened;
    void clear() {
        boxes.clear();
        shortened.clear();
    }
};

// ---- Data prepared by the caller, outside the draw functions -----------------------------

// Which palette entry each set gets, for its whole life. A union takes the colour of its larger
// parent (ties: the smaller id; the smaller parent's when the larger had none), so the growing
// set stays recognisable; otherwise it takes a free entry, the one free longest. Two sets alive
// at the same step never share an entry. While every entry is taken, a new set gets none and is
// drawn in the theme's `uncoloured_set` grey, until an entry is freed: it goes to the largest
// grey set, which keeps it from then on. Singletons are grey: "alone" shows at a glance.
struct SetColours {
    std::map<SetId, int> index;  // palette index; sets not listed are drawn grey
    // Sets coloured after they were made: the step (steps applied) their colour starts at.
    std::map<SetId, std::size_t> coloured_from;
    // The palette index of `id` after `step` steps, or -1 (grey).
    int at(SetId id, std::size_t step) const;
};
SetColours compute_set_colours(const Trace& trace, std::size_t group);

// The group's total complexity per output over the rows learned so far: in batches, a later
// batch's row waits alone with its constant (complexity 1 an output, Timeline's start) but is
// not data yet, so it counts nothing. `points` is the data's row count.
std::vector<int> learned_total_complexity(const TimelineGroupState& state, std::size_t points);

// Total complexity per output dimension of the group at every step 0..steps, over the rows
// learned so far (0 before a first batch).
struct ComplexityHistory {
    std::vector<std::vector<int>> totals;  // [step][dimension]
};
// Seeks through the whole timeline, then back to the step it was at.
ComplexityHistory compute_complexity_history(Timeline& timeline, std::size_t group);

// The classifier's answer for every training point, and on a grid over the data view's axes
// with the other inputs held at their median over the dataset. The grid is a slice whenever
// inputs are left off the axes (domain_map_is_slice); for result_vs_input it has one row.
struct DomainMap {
    Projection projection = Projection::result_vs_input;
    std::size_t input_x = 0;
    std::size_t input_y = 0;
    double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
    int columns = 0;
    int rows = 0;
    std::vector<SetId> cells;       // row-major, row 0 at y_min
    std::vector<SetId> point_sets;  // the classifier's answer per training point, by row
};
// True when the grid holds inputs that are not on the view's axes at their medians.
bool domain_map_is_slice(const Dataset& data, const DataViewSettings& settings);
DomainMap compute_domain_map(const Dataset& data, const Model& model, std::size_t group,
                             const DataViewSettings& settings, int resolution = 96);

// Everything a frame shows. Pointers are borrowed for the duration of the draw call; any may
// be null except `data` and `timeline`, and the views then leave that part out.
struct Frame {
    const Dataset* data = nullptr;
    const Timeline* timeline = nullptr;  // already seeked to the step to show
    std::size_t group = 0;
    const Model* model = nullptr;  // the final model (for the domain map's classes)
    const DomainMap* domains = nullptr;
    const ComplexityHistory* complexity = nullptr;
    const SetColours* colours = nullptr;
    std::optional<PointIndex> hovered;
    std::optional<PointIndex> selected;  // the experiment the scene view replays
    const scenes::Replay* replay = nullptr;
    double replay_time = 0.0;  // seconds on the replay's own clock (replay_pose_at loops it)
    // Only named in the scene's caption: the callers' replay_time already runs at this speed.
    double replay_speed = kDefaultReplaySpeed;
    bool can_replay = true;        // false: the scene view says there is nothing to replay
    double phase = 0.0;            // seconds of animation, for flashing highlights
    std::string title;             // e.g. the scene's name, drawn in the layout's header
    DrawRecord* record = nullptr;  // when set, the views add what they draw where
    // The names the user gave the final model's skills (the studio's), shown wherever a set
    // with that id is named; null or empty: none.
    const run::SkillNames* skill_names = nullptr;
};

// ---- The frame clock ----------------------------------------------------------------------

// Animation (flashing highlights, replayed experiments) advances one tick per studio frame.
// Headless frames read the same clock, so a studio frame and a rendered frame at the same time
// are the same picture.
inline constexpr int kFramesPerSecond = 60;
inline constexpr double kFrameSeconds = 1.0 / kFramesPerSecond;
// The clock after `ticks` ticks, divided at once rather than summed: the same value every run.
inline double clock_seconds(std::size_t ticks) {
    return static_cast<double>(ticks) / kFramesPerSecond;
}

// ---- A run's frames ----------------------------------------------------------------------

// What the views derive from a run for one output group: made once per group (and the domains
// again when the data view's axes change), not per frame.
struct ViewCaches {
    std::size_t group = 0;
    SetColours colours;
    ComplexityHistory complexity;
    std::optional<DomainMap> domains;  // only with a model
};
// Throws std::invalid_argument when `group` does not exist; needs the run's timeline.
ViewCaches compute_view_caches(run::LearnedRun& run, std::size_t group,
                               const DataViewSettings& settings);

// What changes from one frame to the next.
struct FrameMoment {
    std::size_t step = 0;      // steps applied
    double phase = 0.0;        // seconds on the frame clock
    double replay_time = 0.0;  // seconds into the replayed experiment, on its own clock
    double replay_speed = kDefaultReplaySpeed;  // how fast that clock runs (for the caption)
    std::optional<PointIndex> hovered;
    std::optional<PointIndex> selected;
    const scenes::Replay* replay = nullptr;
};

// The frame of `run` at `moment`: seeks the run's timeline to the step. The frame borrows from
// `run` and `caches` until the next seek.
Frame make_frame(run::LearnedRun& run, const ViewCaches& caches, const std::string& title,
                 const FrameMoment& moment);

// ---- Views: each only adds to `draw` -----------------------------------------------------

void draw_scene_view(ImDrawList* draw, const Frame& frame, Rect rect);
void draw_data_view(ImDrawList* draw, const Frame& frame, const DataViewSettings& settings,
                    Rect rect);
void draw_complexity_view(ImDrawList* draw, const Frame& frame, Rect rect);
void draw_inspector(ImDrawList* draw, const Frame& frame, const ViewSettings& settings, Rect rect);
void draw_timeline(ImDrawList* draw, const Frame& frame, Rect rect);
void draw_explanation(ImDrawList* draw, const Frame& frame, const ViewSettings& settings,
                      Rect rect);
// The skills of the frame's group: the final model's once the classifier is trained, before
// that the sets of the step that have grown (they have models, and are not skills yet); per
// skill its name, points, formula per output and its domain from its points.
void draw_skills_table(ImDrawList* draw, const Frame& frame, Rect rect);
// What the skills table puts in a panel of `rect`, line by line, as draw_skills_table draws it.
// The form is the fullest that lists every skill: `full` (a heading, a formula per output, the
// domain beside the last formula or under it), else `two_lines` (the heading and the formulas on
// one line, the domain under it), else `one_line` (the heading and the formulas, as many skills
// as fit, the domain on hover) and an "and N more" line for the rest: never no skill when a
// line fits.
struct SkillsTableLine {
    enum class Style { note, heading, body, dim };
    Style style = Style::body;
    std::string text;
    std::string beside;  // dim words after `text` on the same line (a full skill's domain)
    float indent = 0;
    std::optional<SetId> skill;  // the skill whose colour dot starts the line
    std::size_t points = 0;      // that skill's points (a singleton's dot is grey)
    std::string hover;           // the whole skill, for a line that shortens it
    float y = 0;                 // the line's top
};
struct SkillsTableLayout {
    enum class Form { full, two_lines, one_line };
    Form form = Form::full;
    Rect area;  // the panel's content
    std::vector<SkillsTableLine> lines;
    std::size_t shown = 0;  // skills listed
    std::size_t more = 0;   // skills (or sets) not listed, named by the last line
};
SkillsTableLayout skills_table_layout(const Frame& frame, Rect rect);
// The skills table's note on the final skills: where each domain comes from, and who decides
// between them (the forest alone, or the forest and the group's neighbour rule); `brief` names
// the rule without its conditions.
std::string skills_domain_note(const GroupModel& group, bool brief = false);

// The current step in words. `step` counts applied steps: 0 is the start. Detail: "sets 12 and
// 15 (distance 0.031): y needs degree 2 in q1_0, complexity 3 <= 2 + 2 - merged into set 21".
// Plain: "Sets of 5 and 3 points still fit one curve of degree 2 in q1_0 together, so they
// merge". A set with a name in `names` is called by it as well.
std::string explain_step(const Trace& trace, std::size_t step, Explanation explanation,
                         const run::SkillNames* names = nullptr);
// explain_step's words fitted to `width` pixels at text `scale`, as the explanation line draws
// them: a detail sentence too long loses words from before its verdict (" - stolen", the point
// of the step) and keeps the verdict; any other is shortened at its end. Needs ImGui's font.
std::string fit_explanation(const std::string& words, float scale, float width);
// What the step shown after `step` applied steps did, in one word: "start" (step 0, or a trace
// without steps), "merged" or "refused" (a merge), "dissolved" or "kept" (an artifact),
// "classified" (the classifier trained); the words explain_step's sentence ends with.
std::string_view step_event(const Trace& trace, std::size_t step);

// The set the model inspector shows, and why. Unless a point is pinned, the set the step's
// explanation (explain_step) names: the union a merge made, the first of the two sets a refused
// merge names, the set an artifact check kept; for a dissolved artifact, the set its first
// point joined (the dissolved set no longer exists). Otherwise (the start, the classifier, a
// step of another output group) the largest set, ties to the smaller id.
struct InspectedSet {
    enum class Reason { none, pinned, step, largest };
    Reason reason = Reason::none;  // none: no set to show (no timeline, or no sets)
    SetId set = 0;
    std::optional<SetId> dissolved;  // the artifact set whose points `set` took in
    std::optional<SetId> partner;    // a refused merge: the other set named
};
InspectedSet inspected_set(const Frame& frame, const ViewSettings& settings);

// ---- Geometry shared with callers and tests ----------------------------------------------

// Maps data coordinates to pixels inside a data view's plot area.
struct PlotMapping {
    Rect plot;  // the area inside the axes
    double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
    // A logarithmic y axis (y_min > 0): values below y_min are drawn at it.
    bool log_y = false;
    ImVec2 to_screen(double x, double y) const;
};
PlotMapping data_view_mapping(const Frame& frame, const DataViewSettings& settings, Rect rect);
// The complexity view's axes: a logarithmic y axis from 1 to above the largest total, so the end
// of learning (a handful of models, refusals, artifacts) takes as much height as its start.
PlotMapping complexity_view_mapping(const Frame& frame, Rect rect);
// Where point `p` is drawn in a data view occupying `rect`.
ImVec2 point_position(const Frame& frame, const DataViewSettings& settings, Rect rect,
                      PointIndex p);
// The point nearest `mouse` within `radius` pixels, if any.
std::optional<PointIndex> hit_test_point(const Frame& frame, const DataViewSettings& settings,
                                         Rect rect, ImVec2 mouse, float radius = 8.0f);
// A set's model on the shown output, drawn against the x-axis input only where that is true.
// A model whose family's inputs are the x input alone, or none (a constant), is a function of x:
// `vertices` sample it along x over the set's x range, in x order (two for a line, denser for a
// curve; as many whatever the set's point count). A model that depends on any other input is no
// function of x (consecutive points differ in the inputs the axis leaves out, so a line through
// them would zigzag): `ticks` hold its value at each of the set's points, from all the point's
// inputs, by point; `off_axis` names those other inputs. A set whose points share one x gets
// ticks too, a curve of no length being invisible.
struct ModelCurveVertex {
    double x = 0;
    double y = 0;  // the model's value at x
};
struct ModelTick {
    PointIndex point = 0;
    double x = 0;      // the point's x-axis input
    double model = 0;  // the model's value at the point's inputs
    double value = 0;  // the point's own value: the tick's stem is the residual
};
struct ModelCurve {
    SetId set = 0;
    std::vector<ModelCurveVertex> vertices;
    std::vector<ModelTick> ticks;
    std::vector<int> off_axis;  // inputs of the model's family other than x, in input order
};
// How many vertices a curve of degree 2 or more gets over the whole x axis; a set spanning part
// of it gets its share (and never fewer than 3). At 980 px a vertex every two pixels or so.
constexpr std::size_t kModelSamplesAcrossAxis = 400;
// The inputs of `family` other than the x axis's, in input order: empty for a constant or a
// model of x alone, the ones drawn as a curve.
std::vector<int> inputs_off_axis(const Family& family, std::size_t input_x);
// The legend's words under a set whose model is drawn as ticks: "depends on q1_4", and once
// below the sets what the ticks are.
inline constexpr std::string_view kModelTicksLegend = "ticks: the model at each point's inputs";
std::string model_ticks_note(const std::vector<std::string>& input_names,
                             const std::vector<int>& off_axis);
// Above this many points the data view draws its level of detail: each visible point a square
// (4 vertices, where an anti-aliased disc and its ring take about 90), the points hidden under
// others left out. Software GL (llvmpipe under Xvfb or OSMesa) spends its time per vertex.
constexpr std::size_t kCrowdedPoints = 1000;
// Of points drawn at `at` in that order (later on top), the ones a viewer can see: in each cell
// of a grid of `cell`-pixel squares over `plot`, only the last drawn there, in drawing order. A
// point left out shares its cell with one drawn over it, so it loses at most a sliver of its disc.
std::vector<std::size_t> topmost_in_cells(const std::vector<ImVec2>& at, Rect plot, float cell);
// The models the result-vs-input projection draws at the frame's step, sets by id.
std::vector<ModelCurve> model_curves(const Frame& frame, const DataViewSettings& settings);
// The skill the classifier picks for a training point, drawn as a ring around the point.
struct DomainMark {
    PointIndex point = 0;
    ImVec2 at;  // the point's pixel
    SetId set = 0;
};
// Empty before the classifier is trained or without a domain map.
std::vector<DomainMark> domain_marks(const Frame& frame, const DataViewSettings& settings,
                                     Rect rect);
// The strip right of a data view's plot where its legend of sets is drawn (and which an
// overlay such as the studio's tooltip must leave uncovered).
Rect data_view_legend_rect(const Frame& frame, const DataViewSettings& settings, Rect rect);
// Maps world coordinates (metres) of the replayed experiment to pixels in a scene view: one
// scale for both axes, the camera fixed over every frame of the replay.
struct SceneMapping {
    Rect view;           // where the bodies are drawn: above the ruler and the caption
    double scale = 1.0;  // pixels per metre
    double centre_x = 0.0, centre_y = 0.0;  // the world point at the view's centre
    ImVec2 to_screen(double x, double y) const;
};
// Empty when the frame has no replay to draw (or one without extent).
std::optional<SceneMapping> scene_view_mapping(const Frame& frame, Rect rect);
// The timeline step under a click at `x` (clamped to 0..steps), for scrubbing.
std::size_t timeline_step_at(const Frame& frame, Rect rect, float x);

// ---- Layouts: the same arrangement in the studio and in headless frames -------------------

struct Layout {
    // The explanation line's text height in pixels, with the current ImGui font: what
    // caption_font_size gives when the atlas was built at the frame's UI scale.
    float caption_font_size = 0.0f;
    std::optional<Rect> header;  // title and step counter
    std::optional<Rect> scene;
    std::optional<Rect> data;
    std::optional<Rect> complexity;
    std::optional<Rect> inspector;
    std::optional<Rect> timeline;
    std::optional<Rect> explanation;
    std::optional<Rect> skills;  // the skills table
};

// ---- Text size: one rule for the studio's and the headless frames' text -------------------

// The font atlas is built at kThemeFontSize * UI scale (fonts.hpp), and every text of the views
// is that font size times one of the theme's text scales.
inline constexpr float kMinUiScale = 0.5f;
inline constexpr float kMaxUiScale = 4.0f;
// The UI scale of a headless frame of `width` x `height` when none is asked for. 1 up to
// 1280x720 and for any frame narrower or lower than that, so those frames (and the studio's
// pixel-equal windows) stay exactly as they were. Larger frames are slides seen from afar: the
// scale follows the smaller of width / 1280 and height / 720, rounded down to a quarter (sizes
// in between keep the step below, not an odd font size), at most kMaxUiScale. 1920x1080 gets
// 1.5, 2560x1440 gets 2, 3840x2160 gets 3.
float default_ui_scale(int width, int height);
// The explanation line's text height in pixels at `ui_scale`: kThemeFontSize * ui_scale *
// Theme::caption_scale. The caption is what a viewer of a slide or a video reads, so it must stay
// readable from the back of a room: at least 28 px on a 1920x1080 frame. It keeps the panel
// titles' scale (1.25) rather than a larger one: default_ui_scale already gives 1920x1080
// 28.1 px, 1280x720 frames keep their 18.75 px caption (as the studio draws it), and a larger
// caption would be cut short ("...") sooner, where long merge explanations already fill a
// 1280-wide strip. Raise caption_scale, not this rule, if captions must grow alone.
float caption_font_size(float ui_scale);

// "studio" (every panel), "data" (data view + explanation), "presentation" (scene above the
// skills table, the data large, timeline and explanation).
const std::vector<std::string>& layout_names();
bool is_layout(std::string_view name);
// Throws std::invalid_argument for an unknown name. Without captions the explanation strip is
// left out and the other views take its room. Without a scene to replay (`replays` false:
// Frame::can_replay) the skills table takes the scene's room.
Layout compute_layout(std::string_view name, Rect window, bool captions = true,
                      bool replays = true);
// Fills `window` with the background and draws every view of the layout.
void draw_layout(ImDrawList* draw, const Frame& frame, const ViewSettings& settings,
                 std::string_view name, Rect window);

}  // namespace cocotte::views
