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

}  // namespace

std::string skills_domain_note(const GroupModel& group, bool brief) {
    return std::string("where: each domain ") + run::kDomainSource + "; " +
           between_domains(group, brief);
}

namespace {

bool shows_final_skills(const Frame& frame, const TimelineGroupState* state) {
    return state != nullptr && state->classified && frame.model != nullptr &&
           frame.group < frame.model->groups.size();
}

std::string formula_line(const run::OutputFormula& formula) {
    return formula.output + " = " + formula.formula;
}

std::string domain_line(const run::SkillDescription& skill) {
    std::string text = "where ";
    text += skill.domain_words;
    return text;
}

// The formulas of every output on one line: "x = ..., y = ..., z = ...".
std::string formulas_line(const run::SkillDescription& skill) {
    std::string text;
    for (const run::OutputFormula& formula : skill.formulas) {
        if (!text.empty()) text += ",  ";
        text += formula_line(formula);
    }
    return text;
}

// The skill whole, one line each, as the full form shows it: the tooltip of a shortened one.
std::string whole_skill(const run::SkillDescription& skill, bool final) {
    std::string text = skill_heading(skill, final);
    // Appended piece by piece: GCC 12's -Wrestrict misreads "..." + std::string (its bug
    // 105329).
    for (const run::OutputFormula& formula : skill.formulas) {
        text += '\n';
        text += formula_line(formula);
    }
    text += '\n';
    text += domain_line(skill);
    return text;
}

}  // namespace

SkillsTableLayout skills_table_layout(const Frame& frame, Rect rect) {
    SkillsTableLayout layout;
    layout.area = detail::panel_content(rect, true);
    const TimelineGroupState* state = detail::group_state(frame);
    if (state == nullptr || frame.data == nullptr || frame.group >= frame.data->groups.size())
        return layout;
    const bool final = shows_final_skills(frame, state);
    const Rect area = layout.area;
    const Theme& t = theme();
    const float line = detail::font_size(t.label_scale) * 1.35f;
    const float gap = line * 0.35f;
    // A note says where the domains come from and who decides between them, or that the sets
    // are not skills yet. Two lines at most, so that a skill's rows still fit below it: the
    // neighbour rule's conditions are left out where they would take more.
    std::vector<std::string> note;
    if (final) {
        const GroupModel& group = frame.model->groups[frame.group];
        note = detail::wrap_words(skills_domain_note(group), t.tick_scale, area.width(), 3);
        if (note.size() > 2) {
            note =
                detail::wrap_words(skills_domain_note(group, true), t.tick_scale, area.width(), 2);
        }
    } else {
        note = {"not skills yet: the classifier is trained at the end"};
    }
    const float available = area.height() - line * (static_cast<float>(note.size()) + 0.2f);
    // Every line that fits below the note; only the skills that may fit are described (a step
    // of a large dataset has many sets).
    const auto fitting = static_cast<std::size_t>(std::max(0.0f, std::floor(available / line)));
    const run::SkillsTable table =
        final ? run::describe_skills(*frame.model, *frame.data, frame.group, frame.skill_names,
                                     fitting)
              : run::describe_sets(*state, *frame.data, frame.group, frame.skill_names, fitting);
    if (!final && table.skills.empty()) {
        note = {"no set has grown yet: every point is alone, with a constant model"};
    }
    float y = area.min.y;
    for (const std::string& text : note) {
        layout.lines.push_back({SkillsTableLine::Style::note, text, {}, 0.0f, {}, 0, {}, y});
        y += line;
    }
    y += line * 0.2f;
    const float indent = 18.0f;
    const float width = area.width() - indent;
    const std::string domain_gap = "   ";
    const auto beside = [&](const run::SkillDescription& skill) {
        return !skill.formulas.empty() && detail::text_size(formula_line(skill.formulas.back()) +
                                                                domain_gap + domain_line(skill),
                                                            t.label_scale)
                                                  .x <= width;
    };
    const std::size_t listed = table.skills.size() + table.left_out;
    // The line under the skills: the ones left out, the points still alone.
    const bool tail = table.singletons > 0;
    const auto height_of = [&](float lines, std::size_t skills) {
        return line * lines + gap * static_cast<float>(skills);
    };
    float full_height = tail ? line : 0.0f;
    for (const run::SkillDescription& skill : table.skills)
        full_height +=
            height_of(static_cast<float>(1 + skill.formulas.size() + (beside(skill) ? 0 : 1)), 1);
    const float end = area.max.y;
    if (table.left_out == 0 && y + full_height <= end) {
        layout.form = SkillsTableLayout::Form::full;
    } else if (table.left_out == 0 &&
               y + height_of(2.0f * static_cast<float>(table.skills.size()) + (tail ? 1.0f : 0.0f),
                             0) <=
                   end) {
        layout.form = SkillsTableLayout::Form::two_lines;
    } else {
        layout.form = SkillsTableLayout::Form::one_line;
    }
    for (const run::SkillDescription& skill : table.skills) {
        const bool more = layout.shown + 1 < listed;
        const std::string heading = skill_heading(skill, final);
        // The compact forms' first line: the heading and every formula, the whole on hover.
        const auto push_formulas_line = [&] {
            layout.lines.push_back({SkillsTableLine::Style::heading,
                                    heading + ":   " + formulas_line(skill),
                                    {},
                                    indent,
                                    skill.id,
                                    skill.points,
                                    whole_skill(skill, final),
                                    y});
            y += line;
        };
        if (layout.form == SkillsTableLayout::Form::one_line) {
            // A row that does not fit leaves its line for the "and N more" one.
            if (y + line * ((more || tail) ? 2.0f : 1.0f) > end) break;
            push_formulas_line();
        } else if (layout.form == SkillsTableLayout::Form::two_lines) {
            push_formulas_line();
            layout.lines.push_back(
                {SkillsTableLine::Style::dim, domain_line(skill), {}, indent, {}, 0, {}, y});
            y += line;
        } else {
            layout.lines.push_back({SkillsTableLine::Style::heading,
                                    heading,
                                    {},
                                    indent,
                                    skill.id,
                                    skill.points,
                                    {},
                                    y});
            y += line;
            for (std::size_t i = 0; i + 1 < skill.formulas.size(); ++i) {
                layout.lines.push_back({SkillsTableLine::Style::body,
                                        formula_line(skill.formulas[i]),
                                        {},
                                        indent,
                                        {},
                                        0,
                                        {},
                                        y});
                y += line;
            }
            const std::string last =
                skill.formulas.empty() ? std::string() : formula_line(skill.formulas.back());
            if (beside(skill)) {
                layout.lines.push_back(
                    {SkillsTableLine::Style::body, last, domain_line(skill), indent, {}, 0, {}, y});
                y += line;
            } else {
                if (!last.empty()) {
                    layout.lines.push_back(
                        {SkillsTableLine::Style::body, last, {}, indent, {}, 0, {}, y});
                    y += line;
                }
                layout.lines.push_back(
                    {SkillsTableLine::Style::dim, domain_line(skill), {}, indent, {}, 0, {}, y});
                y += line;
            }
            y += gap;
        }
        ++layout.shown;
    }
    layout.more = listed - layout.shown;
    std::string rest;
    const std::string kind = final ? " skill" : " set";
    if (layout.more > 0) {
        // Appended piece by piece: GCC 12's -Wrestrict misreads "+" + std::string here (its
        // bug 105329) once the note's wrapping is inlined beside it.
        if (layout.shown == 0) {
            // None listed: the panel is too short for even one line per skill.
            rest = std::to_string(layout.more);
            rest += kind;
            if (layout.more != 1) rest += "s";
            rest += ", too many to list in this panel";
        } else {
            rest = "and ";
            rest += std::to_string(layout.more);
            rest += " more";
            rest += kind;
            if (layout.more != 1) rest += "s";
        }
    }
    if (table.singletons > 0 && !table.skills.empty()) {
        rest += (rest.empty() ? "" : ", ") + std::to_string(table.singletons) +
                (table.singletons == 1 ? " point still alone" : " points still alone");
    }
    if (!rest.empty() && y + line <= end)
        layout.lines.push_back({SkillsTableLine::Style::dim, rest, {}, indent, {}, 0, {}, y});
    return layout;
}

void draw_skills_table(ImDrawList* draw, const Frame& frame, Rect rect) {
    const TimelineGroupState* state = detail::group_state(frame);
    const std::size_t step = frame.timeline != nullptr ? frame.timeline->state().step : 0;
    detail::draw_panel(draw, rect,
                       shows_final_skills(frame, state)
                           ? "Skills"
                           : "Sets with models at step " + std::to_string(step));
    const SkillsTableLayout layout = skills_table_layout(frame, rect);
    const Theme& t = theme();
    const Rect& area = layout.area;
    const float line = detail::font_size(t.label_scale) * 1.35f;
    for (const SkillsTableLine& l : layout.lines) {
        const bool note = l.style == SkillsTableLine::Style::note;
        const float scale = note ? t.tick_scale : t.label_scale;
        const ImU32 colour = note || l.style == SkillsTableLine::Style::dim ? t.text_dim : t.text;
        const ImVec2 at(area.min.x + l.indent, l.y);
        if (l.skill) {
            draw->AddCircleFilled(ImVec2(area.min.x + 6, l.y + line * 0.4f), 5.5f,
                                  detail::set_colour(frame, *l.skill, l.points), 12);
        }
        const float width = area.width() - l.indent;
        const std::string shown = detail::fit_text(l.text, scale, width);
        detail::draw_text(draw, at, colour, scale, shown);
        if (!l.beside.empty()) {
            detail::draw_text(draw, ImVec2(at.x + detail::text_size(l.text + "   ", scale).x, at.y),
                              t.text_dim, scale, l.beside);
        }
        const ImVec2 size = detail::text_size(shown, scale);
        const Rect box{at, ImVec2(at.x + size.x, at.y + size.y)};
        if (l.skill) detail::record_box(frame, "skills.row", "skills", box);
        if (frame.record != nullptr && (!l.hover.empty() || shown.size() != l.text.size()))
            frame.record->shortened.push_back({box, l.hover.empty() ? l.text : l.hover});
    }
}

}  // namespace cocotte::views
