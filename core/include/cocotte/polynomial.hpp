// Polynomial families (N, D), their complexity N*d+1, and explicit forms with their evaluation.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace cocotte {

// All polynomials of total degree <= degree in the inputs `inputs` (indices into the dataset's
// inputs, sorted, unique): the paper's F = (N, d), N the degree and d the number of inputs.
// (The model file calls them "dims".)
struct Family {
    int degree = 0;
    std::vector<int> inputs;

    // N * d + 1; the constant family (N = 0 or d = 0) has complexity 1.
    int complexity() const;
    std::size_t coefficient_count() const;  // C(N + d, d), or 1 for a constant
    bool is_constant() const { return degree == 0 || inputs.empty(); }
    // True when every polynomial of this family belongs to `other`.
    bool contained_in(const Family& other) const;
    bool operator==(const Family&) const = default;
    std::string describe(const std::vector<std::string>& input_names) const;
};

// Exponent tuples of total degree <= degree in `variables` variables, lowest degree first,
// then lexicographic (the constant term first): a fixed order, so coefficients are stable.
std::vector<std::vector<int>> exponent_tuples(int degree, std::size_t variables);

// An explicit polynomial. Inputs are mapped to z = (x - center) / half_range (about [-1, 1]
// over the set that was fitted) and the basis is the product of Chebyshev polynomials
// T_e(z) over the family's inputs: the same space as monomials, far better conditioned.
struct Form {
    Family family;
    std::vector<double> center;      // per input of the family
    std::vector<double> half_range;  // per input of the family, > 0
    std::vector<std::vector<int>> exponents;
    std::vector<double> coefficients;

    static Form constant(double value);
    double evaluate(const double* inputs) const;  // `inputs`: all inputs of one point
    Eigen::VectorXd evaluate(const Eigen::MatrixXd& inputs) const;  // one value per row
    // The same polynomial expanded into monomials of the raw inputs, e.g.
    // "0.41 + 1.8*q1_0 - 2.1*q1_0^2"; terms below `relative_cutoff` of the largest are dropped
    // and coefficients are written with `significant_digits` digits (the model file's own
    // "formula" keeps 6; people reading a table want fewer).
    std::string formula(const std::vector<std::string>& input_names, double relative_cutoff = 1e-9,
                        int significant_digits = 6) const;
};

// Basis values of `form`'s family at the given rows of `inputs`: rows x coefficients.
Eigen::MatrixXd basis_matrix(const Form& form, const Eigen::MatrixXd& inputs,
                             const std::vector<std::uint32_t>& rows);

}  // namespace cocotte
