// Tests of polynomial families, exponent tuples, Chebyshev-basis forms and their expansion.
#include <cocotte/polynomial.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace cocotte {
namespace {

// C(n, k) by the multiplicative formula, in floating point (exact for these small values).
std::size_t binomial(int n, int k) {
    double result = 1.0;
    for (int i = 1; i <= k; ++i) result = result * (n - k + i) / i;
    return static_cast<std::size_t>(std::llround(result));
}

double t2(double z) {
    return 2.0 * z * z - 1.0;
}
double t3(double z) {
    return 4.0 * z * z * z - 3.0 * z;
}

// Degree 2 in dims {0, 2} of three inputs; dim 1 is not used.
Form quadratic_form() {
    Form form;
    form.family = Family{2, {0, 2}};
    form.center = {1.0, -2.0};
    form.half_range = {2.0, 0.5};
    form.exponents = exponent_tuples(2, 2);
    form.coefficients = {1.5, -2.0, 0.25, 3.0, -1.0, 0.5};
    return form;
}

// The same polynomial written out by hand in the Chebyshev basis.
double quadratic_by_hand(const double* x) {
    const double z0 = (x[0] - 1.0) / 2.0;
    const double z2 = (x[2] + 2.0) / 0.5;
    // Exponent order: (0,0), (1,0), (0,1), (2,0), (1,1), (0,2).
    return 1.5 - 2.0 * z0 + 0.25 * z2 + 3.0 * t2(z0) - 1.0 * z0 * z2 + 0.5 * t2(z2);
}

// A polynomial written by formula(): "c + c*a^2*b - ..." as (coefficient, exponents) terms.
struct Term {
    double coefficient = 0.0;
    std::vector<std::pair<std::string, int>> factors;
};

std::vector<Term> parse_formula(const std::string& text) {
    std::vector<Term> terms;
    std::size_t position = 0;
    double sign = 1.0;
    if (!text.empty() && text[0] == '-') {
        sign = -1.0;
        position = 1;
    }
    while (position <= text.size()) {
        std::size_t end = text.size();
        double next_sign = 1.0;
        const std::size_t plus = text.find(" + ", position);
        const std::size_t minus = text.find(" - ", position);
        if (plus != std::string::npos && (minus == std::string::npos || plus < minus)) {
            end = plus;
        } else if (minus != std::string::npos) {
            end = minus;
            next_sign = -1.0;
        }
        const std::string piece = text.substr(position, end - position);
        Term term;
        std::size_t star = piece.find('*');
        term.coefficient = sign * std::stod(piece.substr(0, star));
        while (star != std::string::npos) {
            const std::size_t next = piece.find('*', star + 1);
            const std::string factor = piece.substr(star + 1, next - star - 1);
            const std::size_t caret = factor.find('^');
            if (caret == std::string::npos) {
                term.factors.emplace_back(factor, 1);
            } else {
                term.factors.emplace_back(factor.substr(0, caret),
                                          std::stoi(factor.substr(caret + 1)));
            }
            star = next;
        }
        terms.push_back(term);
        if (end == text.size()) break;
        sign = next_sign;
        position = end + 3;
    }
    return terms;
}

// Evaluates parsed terms with named values; also returns the sum of absolute term values.
double evaluate_terms(const std::vector<Term>& terms, const std::vector<std::string>& names,
                      const std::vector<double>& values, double* magnitude) {
    double sum = 0.0;
    *magnitude = 0.0;
    for (const Term& term : terms) {
        double value = term.coefficient;
        for (const auto& [name, power] : term.factors) {
            std::size_t index = 0;
            while (index < names.size() && names[index] != name) ++index;
            EXPECT_LT(index, names.size()) << "unknown name in formula: " << name;
            if (index == names.size()) return 0.0;
            value *= std::pow(values[index], power);
        }
        sum += value;
        *magnitude += std::abs(value);
    }
    return sum;
}

TEST(PolynomialFamilyTest, ComplexityIsDegreeTimesDimensionsPlusOne) {
    EXPECT_EQ((Family{1, {0}}).complexity(), 2);
    EXPECT_EQ((Family{2, {0}}).complexity(), 3);
    EXPECT_EQ((Family{3, {1}}).complexity(), 4);
    EXPECT_EQ((Family{3, {0, 2}}).complexity(), 7);
    EXPECT_EQ((Family{2, {0, 1, 2}}).complexity(), 7);
    EXPECT_EQ((Family{1, {0, 1, 2, 3}}).complexity(), 5);
}

TEST(PolynomialFamilyTest, ConstantsHaveComplexityOne) {
    EXPECT_EQ(Family{}.complexity(), 1);
    EXPECT_EQ((Family{0, {0, 1}}).complexity(), 1);  // degree 0
    EXPECT_EQ((Family{4, {}}).complexity(), 1);      // no dimension
    EXPECT_TRUE((Family{0, {3}}).is_constant());
    EXPECT_TRUE((Family{5, {}}).is_constant());
    EXPECT_FALSE((Family{1, {0}}).is_constant());
}

TEST(PolynomialFamilyTest, CoefficientCountIsBinomial) {
    EXPECT_EQ((Family{1, {0}}).coefficient_count(), 2u);
    EXPECT_EQ((Family{2, {0, 1}}).coefficient_count(), 6u);
    EXPECT_EQ((Family{3, {0, 1, 2}}).coefficient_count(), 20u);
    EXPECT_EQ((Family{4, {0, 1}}).coefficient_count(), 15u);
    for (int degree = 1; degree <= 6; ++degree) {
        for (int d = 1; d <= 5; ++d) {
            Family family{degree, {}};
            for (int k = 0; k < d; ++k) family.inputs.push_back(k);
            EXPECT_EQ(family.coefficient_count(), binomial(degree + d, d))
                << "degree " << degree << ", " << d << " dims";
        }
    }
}

TEST(PolynomialFamilyTest, ConstantHasOneCoefficient) {
    EXPECT_EQ(Family{}.coefficient_count(), 1u);
    EXPECT_EQ((Family{0, {0, 1, 2}}).coefficient_count(), 1u);
    EXPECT_EQ((Family{3, {}}).coefficient_count(), 1u);
}

TEST(PolynomialFamilyTest, ContainedIn) {
    EXPECT_TRUE((Family{1, {0}}).contained_in(Family{2, {0, 1}}));
    EXPECT_TRUE((Family{2, {0, 1}}).contained_in(Family{2, {0, 1}}));
    EXPECT_TRUE((Family{2, {1}}).contained_in(Family{3, {0, 1, 2}}));
    EXPECT_FALSE((Family{2, {0}}).contained_in(Family{1, {0, 1}}));     // degree too high
    EXPECT_FALSE((Family{1, {0, 2}}).contained_in(Family{3, {0, 1}}));  // dim 2 missing
    EXPECT_FALSE((Family{1, {0}}).contained_in(Family{1, {1}}));
    EXPECT_FALSE((Family{1, {0}}).contained_in(Family{}));
    // A constant belongs to every family, whatever its nominal dims.
    EXPECT_TRUE(Family{}.contained_in(Family{1, {4}}));
    EXPECT_TRUE((Family{0, {5}}).contained_in(Family{1, {0}}));
    EXPECT_TRUE((Family{3, {}}).contained_in(Family{}));
}

TEST(PolynomialFamilyTest, Describe) {
    const std::vector<std::string> names = {"a", "b", "c"};
    EXPECT_EQ(Family{}.describe(names), "constant");
    EXPECT_EQ((Family{2, {0, 2}}).describe(names), "degree 2 in a, c");
    EXPECT_EQ((Family{1, {4}}).describe(names), "degree 1 in x4");
}

TEST(ExponentTuplesTest, OrderForTwoVariables) {
    const std::vector<std::vector<int>> expected = {{0, 0}, {1, 0}, {0, 1}, {2, 0}, {1, 1}, {0, 2}};
    EXPECT_EQ(exponent_tuples(2, 2), expected);
}

TEST(ExponentTuplesTest, OrderForOneVariable) {
    const std::vector<std::vector<int>> expected = {{0}, {1}, {2}, {3}};
    EXPECT_EQ(exponent_tuples(3, 1), expected);
}

TEST(ExponentTuplesTest, NoVariablesGivesTheConstantTuple) {
    const std::vector<std::vector<int>> expected = {{}};
    EXPECT_EQ(exponent_tuples(3, 0), expected);
    EXPECT_EQ(exponent_tuples(0, 0), expected);
}

TEST(ExponentTuplesTest, DegreeZeroGivesTheConstantOnly) {
    const std::vector<std::vector<int>> expected = {{0, 0, 0}};
    EXPECT_EQ(exponent_tuples(0, 3), expected);
}

TEST(ExponentTuplesTest, CountUniquenessAndDegreeOrder) {
    for (int degree = 0; degree <= 5; ++degree) {
        for (std::size_t variables = 1; variables <= 4; ++variables) {
            const auto tuples = exponent_tuples(degree, variables);
            ASSERT_EQ(tuples.size(),
                      binomial(degree + static_cast<int>(variables), static_cast<int>(variables)));
            std::set<std::vector<int>> distinct(tuples.begin(), tuples.end());
            EXPECT_EQ(distinct.size(), tuples.size());
            EXPECT_EQ(tuples.front(), std::vector<int>(variables, 0));
            int previous = 0;
            for (const auto& tuple : tuples) {
                ASSERT_EQ(tuple.size(), variables);
                int total = 0;
                for (int e : tuple) {
                    EXPECT_GE(e, 0);
                    total += e;
                }
                EXPECT_LE(total, degree);
                EXPECT_GE(total, previous);  // lowest degree first
                previous = total;
            }
        }
    }
}

TEST(FormTest, ConstantEvaluatesToItsValue) {
    const Form form = Form::constant(2.5);
    EXPECT_TRUE(form.family.is_constant());
    const double x[] = {100.0, -3.0};
    EXPECT_DOUBLE_EQ(form.evaluate(x), 2.5);
    Eigen::MatrixXd rows(3, 2);
    rows << 0, 0, 1, 2, -5, 7;
    const Eigen::VectorXd values = form.evaluate(rows);
    ASSERT_EQ(values.size(), 3);
    for (Eigen::Index i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(values[i], 2.5);
    EXPECT_EQ(form.formula({"a", "b"}), "2.5");
}

TEST(FormTest, EvaluateMatchesHandComputedChebyshevProduct) {
    const Form form = quadratic_form();
    // z0 = z2 = 1: every T_e is 1, so the value is the sum of the coefficients.
    const double at_one[] = {3.0, 100.0, -1.5};
    EXPECT_NEAR(form.evaluate(at_one), 1.5 - 2.0 + 0.25 + 3.0 - 1.0 + 0.5, 1e-12);
    // z0 = z2 = 0: T_1 = 0 and T_2 = -1.
    const double at_center[] = {1.0, -7.0, -2.0};
    EXPECT_NEAR(form.evaluate(at_center), 1.5 - 3.0 - 0.5, 1e-12);
    // z0 = -1, z2 = 0.5: T_1 = -1, 0.5; T_2 = 1, -0.5.
    const double mixed[] = {-1.0, 0.0, -1.75};
    EXPECT_NEAR(form.evaluate(mixed), 1.5 + 2.0 + 0.125 + 3.0 + 0.5 - 0.25, 1e-12);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> uniform(-4.0, 4.0);
    for (int k = 0; k < 50; ++k) {
        const double x[] = {uniform(random), uniform(random), uniform(random)};
        EXPECT_NEAR(form.evaluate(x), quadratic_by_hand(x),
                    1e-9 * (1 + std::abs(quadratic_by_hand(x))));
    }
}

TEST(FormTest, EvaluateCubicInOneVariable) {
    Form form;
    form.family = Family{3, {1}};
    form.center = {0.5};
    form.half_range = {1.5};
    form.exponents = exponent_tuples(3, 1);
    form.coefficients = {0.5, 1.0, -2.0, 0.75};
    for (double x1 : {-1.0, 0.0, 0.3, 2.0, 5.0}) {
        const double x[] = {42.0, x1};
        const double z = (x1 - 0.5) / 1.5;
        EXPECT_NEAR(form.evaluate(x), 0.5 + z - 2.0 * t2(z) + 0.75 * t3(z), 1e-12) << x1;
    }
}

TEST(FormTest, MatrixEvaluateMatchesPointEvaluate) {
    const Form form = quadratic_form();
    Eigen::MatrixXd rows(4, 3);
    rows << 3, 100, -1.5, 1, -7, -2, -1, 0, -1.75, 0.2, 0.4, 0.6;
    const Eigen::VectorXd values = form.evaluate(rows);
    ASSERT_EQ(values.size(), 4);
    for (Eigen::Index i = 0; i < 4; ++i) {
        const double x[] = {rows(i, 0), rows(i, 1), rows(i, 2)};
        EXPECT_DOUBLE_EQ(values[i], form.evaluate(x));
        EXPECT_NEAR(values[i], quadratic_by_hand(x), 1e-12);
    }
}

TEST(BasisMatrixTest, AgreesWithEvaluate) {
    const Form form = quadratic_form();
    std::mt19937 random(11);
    std::uniform_real_distribution<double> uniform(-3.0, 3.0);
    Eigen::MatrixXd inputs(10, 3);
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
        for (Eigen::Index j = 0; j < 3; ++j) inputs(i, j) = uniform(random);
    }
    const std::vector<std::uint32_t> rows = {7, 2, 2, 9, 0};
    const Eigen::MatrixXd basis = basis_matrix(form, inputs, rows);
    ASSERT_EQ(basis.rows(), 5);
    ASSERT_EQ(basis.cols(), 6);
    const Eigen::Map<const Eigen::VectorXd> coefficients(form.coefficients.data(), 6);
    const Eigen::VectorXd values = basis * coefficients;
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const double x[] = {inputs(rows[r], 0), inputs(rows[r], 1), inputs(rows[r], 2)};
        EXPECT_NEAR(values[static_cast<Eigen::Index>(r)], form.evaluate(x), 1e-12);
        // Column 0 is the constant T_0 T_0; column 1 is T_1(z0).
        EXPECT_DOUBLE_EQ(basis(static_cast<Eigen::Index>(r), 0), 1.0);
        EXPECT_NEAR(basis(static_cast<Eigen::Index>(r), 1), (x[0] - 1.0) / 2.0, 1e-15);
        EXPECT_NEAR(basis(static_cast<Eigen::Index>(r), 5), t2((x[2] + 2.0) / 0.5), 1e-12);
    }
}

TEST(BasisMatrixTest, ConstantFormHasOneColumnOfOnes) {
    const Form form = Form::constant(3.0);
    Eigen::MatrixXd inputs(3, 2);
    inputs << 1, 2, 3, 4, 5, 6;
    const Eigen::MatrixXd basis = basis_matrix(form, inputs, {0, 1, 2});
    ASSERT_EQ(basis.rows(), 3);
    ASSERT_EQ(basis.cols(), 1);
    for (Eigen::Index i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(basis(i, 0), 1.0);
}

// Degree 1 in one variable: a0 + a1 (x - c) / h = (a0 - a1 c / h) + (a1 / h) x.
Form line_form(double a0, double a1, double center, double half_range) {
    Form form;
    form.family = Family{1, {0}};
    form.center = {center};
    form.half_range = {half_range};
    form.exponents = exponent_tuples(1, 1);
    form.coefficients = {a0, a1};
    return form;
}

TEST(FormulaTest, LineInOneVariable) {
    // 5 + (x - 2) / 0.5 = 1 + 2x.
    EXPECT_EQ(line_form(5.0, 1.0, 2.0, 0.5).formula({"x"}), "1 + 2*x");
    // 1 - (x - 2) / 0.5 = 5 - 2x.
    EXPECT_EQ(line_form(1.0, -1.0, 2.0, 0.5).formula({"x"}), "5 - 2*x");
    // -5 + (x - 2) / 0.5 = -9 + 2x.
    EXPECT_EQ(line_form(-5.0, 1.0, 2.0, 0.5).formula({"x"}), "-9 + 2*x");
    // 3 + 1.5 (x + 1) / 3 = 3.5 + 0.5x, with the input's own name.
    EXPECT_EQ(line_form(3.0, 1.5, -1.0, 3.0).formula({"q1_0"}), "3.5 + 0.5*q1_0");
}

TEST(FormulaTest, UnnamedInputFallsBackToIndex) {
    Form form = line_form(5.0, 1.0, 2.0, 0.5);
    form.family.inputs = {2};
    EXPECT_EQ(form.formula({"a"}), "1 + 2*x2");
}

TEST(FormulaTest, QuadraticInOneVariable) {
    // T_2(x) = 2x^2 - 1 with center 0 and half range 1: 1 + 3 T_2 = -2 + 6x^2.
    Form form;
    form.family = Family{2, {0}};
    form.center = {0.0};
    form.half_range = {1.0};
    form.exponents = exponent_tuples(2, 1);
    form.coefficients = {1.0, 0.0, 3.0};
    EXPECT_EQ(form.formula({"x"}), "-2 + 6*x^2");
}

TEST(FormulaTest, DropsTermsBelowTheCutoff) {
    // 1 + 1e-12 x: the x term is far below 1e-9 of the largest.
    EXPECT_EQ(line_form(1.0, 1e-12, 0.0, 1.0).formula({"x"}), "1");
    // With no cutoff it stays.
    EXPECT_NE(line_form(1.0, 1e-12, 0.0, 1.0).formula({"x"}, 0.0).find("*x"), std::string::npos);
}

TEST(FormulaTest, DropsAConstantBelowTheCutoff) {
    // 1e-12 + x: the constant term is below 1e-9 of the largest, so it should go like any other.
    const std::string text = line_form(1e-12, 1.0, 0.0, 1.0).formula({"x"});
    EXPECT_EQ(text, "1*x");
}

TEST(FormulaTest, SignificantDigitsAreTheCallersChoice) {
    // 1.23456 - 9.87654 x (center 0, half range 1): six digits by default, three on request.
    EXPECT_EQ(line_form(1.23456, -9.87654, 0.0, 1.0).formula({"x"}), "1.23456 - 9.87654*x");
    EXPECT_EQ(line_form(1.23456, -9.87654, 0.0, 1.0).formula({"x"}, 1e-9, 3), "1.23 - 9.88*x");
}

TEST(FormulaTest, AllZeroIsZero) {
    EXPECT_EQ(line_form(0.0, 0.0, 1.0, 2.0).formula({"x"}), "0");
}

TEST(FormulaTest, ExpansionEvaluatesLikeTheForm) {
    const std::vector<std::string> names = {"a", "b", "c"};
    std::mt19937 random(3);
    std::uniform_real_distribution<double> uniform(-2.0, 2.0);
    for (int trial = 0; trial < 5; ++trial) {
        Form form;
        form.family = trial % 2 == 0 ? Family{2, {0, 2}} : Family{3, {0, 1, 2}};
        const std::size_t d = form.family.inputs.size();
        for (std::size_t t = 0; t < d; ++t) {
            form.center.push_back(uniform(random));
            form.half_range.push_back(0.5 + std::abs(uniform(random)));
        }
        form.exponents = exponent_tuples(form.family.degree, d);
        for (std::size_t k = 0; k < form.exponents.size(); ++k) {
            form.coefficients.push_back(uniform(random));
        }
        const std::string text = form.formula(names, 0.0);
        const auto terms = parse_formula(text);
        EXPECT_GT(terms.size(), 1u) << text;
        for (int point = 0; point < 5; ++point) {
            const std::vector<double> x = {uniform(random), uniform(random), uniform(random)};
            double magnitude = 0.0;
            const double expanded = evaluate_terms(terms, names, x, &magnitude);
            // Coefficients are printed with 6 significant digits.
            EXPECT_NEAR(expanded, form.evaluate(x.data()), 1e-5 * (1.0 + magnitude))
                << text << " at (" << x[0] << ", " << x[1] << ", " << x[2] << ")";
        }
    }
}

TEST(FormulaTest, TwoVariableLineExpandsExactly) {
    // 1 + (a - 1) / 2 + 3 (b + 1) / 4 = 1.25 + 0.5a + 0.75b.
    Form form;
    form.family = Family{1, {0, 1}};
    form.center = {1.0, -1.0};
    form.half_range = {2.0, 4.0};
    form.exponents = exponent_tuples(1, 2);
    form.coefficients = {1.0, 1.0, 3.0};
    const auto terms = parse_formula(form.formula({"a", "b"}));
    ASSERT_EQ(terms.size(), 3u) << form.formula({"a", "b"});
    double constant = 0.0, a = 0.0, b = 0.0;
    for (const Term& term : terms) {
        if (term.factors.empty()) {
            constant = term.coefficient;
        } else {
            ASSERT_EQ(term.factors.size(), 1u);
            EXPECT_EQ(term.factors[0].second, 1);
            (term.factors[0].first == "a" ? a : b) = term.coefficient;
        }
    }
    EXPECT_DOUBLE_EQ(constant, 1.25);
    EXPECT_DOUBLE_EQ(a, 0.5);
    EXPECT_DOUBLE_EQ(b, 0.75);
}

}  // namespace
}  // namespace cocotte
