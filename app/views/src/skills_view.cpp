// The skills table: per skill its name, points, formula per output and its domain in words,
// the final model's once the classifier is trained, the step's grown sets before.
#include <algorithm>
#include <charconv>
#include <string>
#include <vector>

#include <cocotte/views/theme.hpp>
#include <cocotte/views/views.hpp>

#include "plot.hpp"
#include "sets.hpp"

namespace cocotte::views {
namespace {

// The fewest lines a skill takes: its heading and a formula per output, the domain beside the
// last formula when there is room for it (else on a line of its own).
std::size_t fewest_lines_per_skill(std::size_t outputs) {
    return outputs + 1;
}

std::string skill_heading(const run::SkillDescription& skill, bool final) {
    const std::string what = (final ? "skill " : "set ") + std::to_string(skill.id);
    const std::string points =
        std::to_string(skill.points) + (skill.points == 1 ? " point" : " points");
    return (skill.name.empty() ? what : skill.name + "  \u00b7  " + what) + "  \u00b7  " + points;
}

// Who decides between the domains: the forest alone (the paper's), or the forest overruled by
// the neighbour rule (README, "Neighbour rule"). `brief`: the rule named without its conditions,
// for a panel where the whole sentence would leave no line for a skill.
std::string between_domains(const GroupModel& group, bool brief) {
    if (!group.neighbour_rule) return "between them the forest decides";
    const NeighbourRule& rule = *group.neighbour_rule;
    const std::string neighbours = std::to_string(rule.neighbours());
    if (brief) {
        return "between them the forest decides, or else the " + neighbours +
               " nearest training points";
    }
    char margin[32];
    const auto written = std::to_chars(margin, margin + sizeof margin, rule.margin());
    return "between them the forest decides, unless its vote margin is at most " +
           std::string(margin, written.ptr) + " or its skill explains none of the " + neighbours +
           " nearest training points: then the skill explaining most of them";
}

// `text` in lines no wider than `width`, broken between words; at most `most` lines, the last
// shortened with "..." when the words do not fit.
std::vector<std::string> wrap_words(const std::string& text, float scale, float width,
                                    std::size_t most) {
    std::vector<std::string> lines;
    std::string current;
    std::size_t at = 0;
    while (at < text.size()) {
        const std::size_t space = text.find(' ', at);
        const std::string word = text.substr(at, space == std::string::npos ? space : space - at);
        at = space == std::string::npos ? text.size() : space + 1;
        const std::string longer = current.empty() ? word : current + " " + word;
        if (current.empty() || detail::text_size(longer, scale).x <= width ||
            lines.size() + 1 == most) {
            current = longer;
        } else {
            lines.push_back(current);
            current = word;
        }
    }
    if (!current.empty() || lines.empty()) lines.push_back(current);
    return lines;
}

}  // namespace

std::string skills_domain_note(const GroupModel& group, bool brief) {
    return std::string("where: each domain ") + run::kDomainSource + "; " +
           between_domains(group, brief);
}

void draw_skills_table(ImDrawList* draw, const Frame& frame, Rect rect) {
    const TimelineGroupState* state = detail::group_state(frame);
    const bool final = state != nullptr && state->classified && frame.model != nullptr &&
                       frame.group < frame.model->groups.size();
    const std::size_t step = frame.timeline != nullptr ? frame.timeline->state().step : 0;
    const Rect area = detail::draw_panel(
        draw, rect, final ? "Skills" : "Sets with models at step " + std::to_string(step));
    if (state == nullptr || frame.data == nullptr || frame.group >= frame.data->groups.size())
        return;
    const Theme& t = theme();
    const float line = detail::font_size(t.label_scale) * 1.35f;
    const float gap = line * 0.35f;
    const std::size_t outputs = frame.data->groups[frame.group].outputs.size();
    // A note says where the domains come from and who decides between them, or that the sets
    // are not skills yet. Two lines at most, so that a skill's rows still fit below it: the
    // neighbour rule's conditions are left out where they would take more.
    std::vector<std::string> note;
    if (final) {
        const GroupModel& group = frame.model->groups[frame.group];
        note = wrap_words(skills_domain_note(group), t.tick_scale, area.width(), 3);
        if (note.size() > 2) {
            note = wrap_words(skills_domain_note(group, true), t.tick_scale, area.width(), 2);
        }
    } else {
        note = {"not skills yet: the classifier is trained at the end"};
    }
    const float available = area.height() - line * (static_cast<float>(note.size()) + 0.2f);
    const auto rows = static_cast<std::size_t>(
        std::max(0.0f, (available - line) / (line * fewest_lines_per_skill(outputs) + gap)));
    // Only the rows that may fit are described: a step of a large dataset has many sets.
    const run::SkillsTable table =
        final
            ? run::describe_skills(*frame.model, *frame.data, frame.group, frame.skill_names, rows)
            : run::describe_sets(*state, *frame.data, frame.group, frame.skill_names, rows);
    ImVec2 at = area.min;
    const auto write = [&](ImU32 colour, float scale, const std::string& text, float indent) {
        detail::draw_text(draw, ImVec2(at.x + indent, at.y), colour, scale,
                          detail::fit_text(text, scale, area.width() - indent));
        at.y += line;
    };
    if (!final && table.skills.empty()) {
        note = {"no set has grown yet: every point is alone, with a constant model"};
    }
    for (const std::string& text : note) write(t.text_dim, t.tick_scale, text, 0.0f);
    at.y += line * 0.2f;
    const float indent = 18.0f;
    const float width = area.width() - indent;
    const std::string domain_gap = "   ";
    std::size_t drawn = 0;
    for (const run::SkillDescription& skill : table.skills) {
        const std::string domain = "where " + skill.domain_words;
        const std::string last = skill.formulas.empty() ? std::string()
                                                        : skill.formulas.back().output + " = " +
                                                              skill.formulas.back().formula;
        const bool beside = !last.empty() &&
                            detail::text_size(last + domain_gap + domain, t.label_scale).x <= width;
        const std::size_t lines = 1 + skill.formulas.size() + (beside ? 0 : 1);
        // A row that does not fit whole is left for the "+N" line, kept room for below.
        const bool more = drawn + 1 < table.skills.size() || table.left_out > 0;
        if (at.y + line * static_cast<float>(lines + (more ? 1 : 0)) > area.max.y) break;
        draw->AddCircleFilled(ImVec2(at.x + 6, at.y + line * 0.4f), 5.5f,
                              detail::set_colour(frame, skill.id, skill.points), 12);
        write(t.text, t.label_scale, skill_heading(skill, final), indent);
        for (std::size_t i = 0; i + 1 < skill.formulas.size(); ++i) {
            const run::OutputFormula& formula = skill.formulas[i];
            write(t.text, t.label_scale, formula.output + " = " + formula.formula, indent);
        }
        if (beside) {
            detail::draw_text(
                draw,
                ImVec2(at.x + indent + detail::text_size(last + domain_gap, t.label_scale).x, at.y),
                t.text_dim, t.label_scale, domain);
            write(t.text, t.label_scale, last, indent);
        } else {
            if (!last.empty()) write(t.text, t.label_scale, last, indent);
            write(t.text_dim, t.label_scale, domain, indent);
        }
        at.y += gap;
        ++drawn;
    }
    const std::size_t left_out = table.left_out + (table.skills.size() - drawn);
    std::string rest;
    if (left_out > 0) {
        // Appended piece by piece: GCC 12's -Wrestrict misreads "+" + std::string here (its
        // bug 105329) once the note's wrapping is inlined beside it.
        // None drawn: they are not "smaller" than anything shown, the panel is too short.
        rest = drawn == 0 ? "" : "+";
        rest += std::to_string(left_out);
        rest += drawn == 0 ? "" : " smaller";
        rest += final ? " skill" : " set";
        if (left_out != 1) rest += "s";
        if (drawn == 0) rest += ", too many lines to list in this panel";
    }
    if (table.singletons > 0 && !table.skills.empty()) {
        rest += (rest.empty() ? "" : ", ") + std::to_string(table.singletons) +
                (table.singletons == 1 ? " point still alone" : " points still alone");
    }
    if (!rest.empty() && at.y + line <= area.max.y) write(t.text_dim, t.label_scale, rest, indent);
}

}  // namespace cocotte::views
