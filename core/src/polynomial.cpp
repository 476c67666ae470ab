// Families, exponent tuples, Chebyshev-basis forms and their expansion into monomials.
#include <cocotte/polynomial.hpp>

#include <cocotte/dataset.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace cocotte {
namespace {

std::string input_label(const std::vector<std::string>& input_names, int dim) {
    const auto index = static_cast<std::size_t>(dim);
    if (index < input_names.size()) return input_names[index];
    std::string label("x");
    label.append(std::to_string(dim));
    return label;
}

}  // namespace

int Family::complexity() const {
    if (is_constant()) return 1;
    return degree * static_cast<int>(inputs.size()) + 1;
}

std::size_t Family::coefficient_count() const {
    if (is_constant()) return 1;
    // C(N + d, d), computed incrementally to stay exact.
    std::size_t result = 1;
    const std::size_t d = inputs.size();
    for (std::size_t k = 1; k <= d; ++k) result = result * (degree + k) / k;
    return result;
}

bool Family::contained_in(const Family& other) const {
    if (is_constant()) return true;
    if (degree > other.degree) return false;
    return std::includes(other.inputs.begin(), other.inputs.end(), inputs.begin(), inputs.end());
}

std::string Family::describe(const std::vector<std::string>& input_names) const {
    if (is_constant()) return "constant";
    std::ostringstream text;
    text << "degree " << degree << " in ";
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        if (i > 0) text << ", ";
        text << input_label(input_names, inputs[i]);
    }
    return text.str();
}

namespace {

void append_tuples(int remaining, std::size_t position, std::vector<int>& current,
                   std::vector<std::vector<int>>& out) {
    if (position == current.size()) {
        out.push_back(current);
        return;
    }
    for (int e = remaining; e >= 0; --e) {
        current[position] = e;
        append_tuples(remaining - e, position + 1, current, out);
    }
    current[position] = 0;
}

// T_0 .. T_degree at z.
void chebyshev_values(double z, int degree, double* out) {
    out[0] = 1.0;
    if (degree >= 1) out[1] = z;
    for (int k = 2; k <= degree; ++k) out[k] = 2.0 * z * out[k - 1] - out[k - 2];
}

}  // namespace

std::vector<std::vector<int>> exponent_tuples(int degree, std::size_t variables) {
    std::vector<std::vector<int>> result;
    if (variables == 0) {
        result.emplace_back();
        return result;
    }
    std::vector<int> current(variables, 0);
    for (int total = 0; total <= degree; ++total) {
        std::vector<std::vector<int>> level;
        append_tuples(total, 0, current, level);
        for (auto& tuple : level) {
            int sum = 0;
            for (int e : tuple) sum += e;
            if (sum == total) result.push_back(std::move(tuple));
        }
    }
    return result;
}

Form Form::constant(double value) {
    Form form;
    form.exponents = {{}};
    form.coefficients = {value};
    return form;
}

double Form::evaluate(const double* inputs) const {
    const std::size_t d = family.is_constant() ? 0 : family.inputs.size();
    if (d == 0) return coefficients.empty() ? 0.0 : coefficients[0];
    const int n = family.degree;
    // Stack storage for the usual small cases keeps evaluation allocation-free.
    double stack_values[64];
    std::vector<double> heap_values;
    double* values = stack_values;
    const std::size_t needed = d * static_cast<std::size_t>(n + 1);
    if (needed > 64) {
        heap_values.resize(needed);
        values = heap_values.data();
    }
    for (std::size_t t = 0; t < d; ++t) {
        const double z = (inputs[family.inputs[t]] - center[t]) / half_range[t];
        chebyshev_values(z, n, values + t * (n + 1));
    }
    double sum = 0.0;
    for (std::size_t k = 0; k < exponents.size(); ++k) {
        double term = coefficients[k];
        for (std::size_t t = 0; t < d; ++t) term *= values[t * (n + 1) + exponents[k][t]];
        sum += term;
    }
    return sum;
}

Eigen::VectorXd Form::evaluate(const Eigen::MatrixXd& inputs) const {
    Eigen::VectorXd out(inputs.rows());
    std::vector<double> row;
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
        copy_row(inputs, i, row);
        out[i] = evaluate(row.data());
    }
    return out;
}

Eigen::MatrixXd basis_matrix(const Form& form, const Eigen::MatrixXd& inputs,
                             const std::vector<std::uint32_t>& rows) {
    const std::size_t m = form.exponents.size();
    Eigen::MatrixXd basis(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(m));
    const std::size_t d = form.family.is_constant() ? 0 : form.family.inputs.size();
    const int n = form.family.degree;
    std::vector<double> values(d * static_cast<std::size_t>(n + 1));
    for (std::size_t r = 0; r < rows.size(); ++r) {
        for (std::size_t t = 0; t < d; ++t) {
            const double x = inputs(rows[r], form.family.inputs[t]);
            chebyshev_values((x - form.center[t]) / form.half_range[t], n,
                             values.data() + t * (n + 1));
        }
        for (std::size_t k = 0; k < m; ++k) {
            double term = 1.0;
            for (std::size_t t = 0; t < d; ++t) term *= values[t * (n + 1) + form.exponents[k][t]];
            basis(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) = term;
        }
    }
    return basis;
}

namespace {

using Monomials = std::map<std::vector<int>, double>;  // exponents per family dim -> coefficient

// Coefficients in x of T_e((x - c) / h), lowest power first.
std::vector<double> chebyshev_in_raw_variable(int e, double c, double h) {
    // T_k in z by the recurrence on coefficient vectors.
    std::vector<std::vector<double>> t(static_cast<std::size_t>(e) + 1);
    t[0] = {1.0};
    if (e >= 1) t[1] = {0.0, 1.0};
    for (int k = 2; k <= e; ++k) {
        std::vector<double> next(static_cast<std::size_t>(k) + 1, 0.0);
        for (std::size_t i = 0; i < t[k - 1].size(); ++i) next[i + 1] += 2.0 * t[k - 1][i];
        for (std::size_t i = 0; i < t[k - 2].size(); ++i) next[i] -= t[k - 2][i];
        t[k] = std::move(next);
    }
    // Substitute z = a x + b with a = 1/h, b = -c/h.
    const double a = 1.0 / h;
    const double b = -c / h;
    std::vector<double> result(static_cast<std::size_t>(e) + 1, 0.0);
    std::vector<double> power = {1.0};  // (a x + b)^k
    for (std::size_t k = 0; k < t[e].size(); ++k) {
        for (std::size_t i = 0; i < power.size(); ++i) result[i] += t[e][k] * power[i];
        std::vector<double> next(power.size() + 1, 0.0);
        for (std::size_t i = 0; i < power.size(); ++i) {
            next[i] += b * power[i];
            next[i + 1] += a * power[i];
        }
        power = std::move(next);
    }
    return result;
}

Monomials expand(const Form& form) {
    Monomials total;
    const std::size_t d = form.family.is_constant() ? 0 : form.family.inputs.size();
    for (std::size_t k = 0; k < form.exponents.size(); ++k) {
        Monomials term;
        term[std::vector<int>(d, 0)] = form.coefficients[k];
        for (std::size_t t = 0; t < d; ++t) {
            const auto factor =
                chebyshev_in_raw_variable(form.exponents[k][t], form.center[t], form.half_range[t]);
            Monomials next;
            for (const auto& [exps, coef] : term) {
                for (std::size_t p = 0; p < factor.size(); ++p) {
                    if (factor[p] == 0.0) continue;
                    auto e = exps;
                    e[t] += static_cast<int>(p);
                    next[e] += coef * factor[p];
                }
            }
            term = std::move(next);
        }
        for (const auto& [exps, coef] : term) total[exps] += coef;
    }
    return total;
}

std::string format_coefficient(double value, int significant_digits) {
    std::ostringstream text;
    text.precision(significant_digits);
    text << value;
    return text.str();
}

}  // namespace

std::string Form::formula(const std::vector<std::string>& input_names, double relative_cutoff,
                          int significant_digits) const {
    const Monomials monomials = expand(*this);
    // Lowest degree first; within a degree, higher powers of the family's first dimensions
    // first (x^2, x*y, y^2), the order in which people write polynomials.
    std::vector<std::pair<std::vector<int>, double>> ordered(monomials.begin(), monomials.end());
    std::stable_sort(ordered.begin(), ordered.end(), [](const auto& a, const auto& b) {
        int da = 0, db = 0;
        for (int e : a.first) da += e;
        for (int e : b.first) db += e;
        if (da != db) return da < db;
        return a.first > b.first;
    });
    double largest = 0.0;
    for (const auto& [exps, coef] : ordered) largest = std::max(largest, std::abs(coef));
    std::string text;
    for (const auto& [exps, coef] : ordered) {
        if (std::abs(coef) <= relative_cutoff * largest) continue;
        std::string monomial;
        for (std::size_t t = 0; t < exps.size(); ++t) {
            if (exps[t] == 0) continue;
            monomial.append("*").append(input_label(input_names, family.inputs[t]));
            if (exps[t] > 1) monomial.append("^").append(std::to_string(exps[t]));
        }
        const bool negative = coef < 0.0;
        const std::string magnitude =
            format_coefficient(std::abs(coef), std::max(significant_digits, 1));
        if (text.empty()) {
            if (negative) text.append("-");
        } else {
            text.append(negative ? " - " : " + ");
        }
        text.append(magnitude).append(monomial);
    }
    return text.empty() ? "0" : text;
}

}  // namespace cocotte
