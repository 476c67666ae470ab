// What the neighbour rule costs where many queries are made, and a check that its k-d tree
// answers as the scan over every training point does: the model file's load, then the studio's
// domain map (a 96 x 96 grid over two inputs, the others at their medians, as
// views::compute_domain_map builds it) and a file's rows, each chosen by the forest alone, by the
// rule scanning every training point and by the rule's tree.
// Usage: bench_neighbour_rule MODEL.json DATA.csv STRUCTURE.txt [INPUT_X INPUT_Y]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <cocotte/dataset.hpp>
#include <cocotte/io.hpp>
#include <cocotte/model.hpp>
#include <cocotte/model_file.hpp>

namespace {

using Clock = std::chrono::steady_clock;

double milliseconds_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The grid of views::compute_domain_map: cell centres over the data's range of the two inputs,
// every other input at its median over the data.
Eigen::MatrixXd domain_grid(const cocotte::Dataset& data, Eigen::Index x, Eigen::Index y,
                            int cells) {
    Eigen::MatrixXd grid(cells * cells, data.inputs.cols());
    for (Eigen::Index c = 0; c < data.inputs.cols(); ++c) {
        std::vector<double> column(data.inputs.col(c).begin(), data.inputs.col(c).end());
        std::nth_element(column.begin(), column.begin() + column.size() / 2, column.end());
        grid.col(c).setConstant(column[column.size() / 2]);
    }
    const double x_min = data.inputs.col(x).minCoeff(), x_max = data.inputs.col(x).maxCoeff();
    const double y_min = data.inputs.col(y).minCoeff(), y_max = data.inputs.col(y).maxCoeff();
    for (int row = 0; row < cells; ++row) {
        for (int column = 0; column < cells; ++column) {
            grid(row * cells + column, x) = x_min + (x_max - x_min) * (column + 0.5) / cells;
            grid(row * cells + column, y) = y_min + (y_max - y_min) * (row + 0.5) / cells;
        }
    }
    return grid;
}

// Times the three ways of choosing a skill for every row of `queries`; false when the tree and
// the scan disagree anywhere.
bool measure(const char* name, const cocotte::GroupModel& group, const Eigen::MatrixXd& queries) {
    auto start = Clock::now();
    const std::vector<cocotte::SetId> forest = group.classifier.predict(queries);
    const double forest_ms = milliseconds_since(start);
    start = Clock::now();
    const std::vector<double> margins = group.classifier.vote_margins(queries);
    const double margins_ms = milliseconds_since(start);
    const cocotte::NeighbourRule& rule = *group.neighbour_rule;
    std::vector<double> row;
    std::vector<cocotte::SetId> scan(forest.size()), tree(forest.size());
    start = Clock::now();
    for (Eigen::Index i = 0; i < queries.rows(); ++i) {
        cocotte::copy_row(queries, i, row);
        const auto r = static_cast<std::size_t>(i);
        scan[r] = rule.choose_by_scan(row.data(), forest[r], margins[r]);
    }
    const double scan_ms = milliseconds_since(start);
    start = Clock::now();
    for (Eigen::Index i = 0; i < queries.rows(); ++i) {
        cocotte::copy_row(queries, i, row);
        const auto r = static_cast<std::size_t>(i);
        tree[r] = rule.choose(row.data(), forest[r], margins[r]);
    }
    const double tree_ms = milliseconds_since(start);
    start = Clock::now();
    const std::vector<cocotte::SetId> whole = group.choose_skills(queries);
    const double whole_ms = milliseconds_since(start);
    std::size_t overridden = 0;
    for (std::size_t r = 0; r < forest.size(); ++r) overridden += tree[r] != forest[r];
    const bool same = scan == tree && whole == tree;
    std::printf(
        "%s: %zu queries, %zu training points, K %zu; forest %.1f ms, vote margins %.1f ms, "
        "rule by scan %.1f ms, rule by tree %.1f ms, choose_skills (forest, margins, tree) "
        "%.1f ms; the rule overrides the forest on %zu; tree and scan %s\n",
        name, forest.size(), static_cast<std::size_t>(rule.inputs().rows()), rule.neighbours(),
        forest_ms, margins_ms, scan_ms, tree_ms, whole_ms, overridden,
        same ? "agree on every query" : "DISAGREE");
    return same;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4 && argc != 6) {
        std::fprintf(stderr,
                     "usage: bench_neighbour_rule MODEL.json DATA.csv STRUCTURE.txt "
                     "[INPUT_X INPUT_Y]\n");
        return 2;
    }
    auto start = Clock::now();
    const cocotte::Model model = cocotte::load_model(argv[1]);
    const double load_ms = milliseconds_since(start);
    const cocotte::Dataset data = cocotte::read_dataset(argv[2], argv[3]);
    std::printf("model file loaded in %.1f ms\n", load_ms);
    Eigen::Index x = 0, y = 1;
    if (argc == 6) {
        const auto index = [&](const std::string& name) {
            const auto it = std::find(data.input_names.begin(), data.input_names.end(), name);
            return static_cast<Eigen::Index>(it - data.input_names.begin());
        };
        x = index(argv[4]);
        y = index(argv[5]);
        if (x >= data.inputs.cols() || y >= data.inputs.cols()) {
            std::fprintf(stderr, "no such input\n");
            return 2;
        }
    }
    bool same = true;
    for (const cocotte::GroupModel& group : model.groups) {
        if (!group.neighbour_rule) {
            std::fprintf(stderr, "the model has no neighbour rule\n");
            return 2;
        }
        same = measure("domain map 96 x 96", group, domain_grid(data, x, y, 96)) && same;
        same = measure("the data's rows", group, data.inputs) && same;
    }
    return same ? 0 : 1;
}
