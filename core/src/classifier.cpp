// The domain classifier over OpenCV's random forest, seeded and serialised to text.
#include <cocotte/classifier.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

namespace cocotte {

struct Classifier::Forest {
    cv::Ptr<cv::ml::RTrees> trees;
};

namespace {

cv::Mat to_float_rows(const Eigen::MatrixXd& inputs) {
    cv::Mat samples(static_cast<int>(inputs.rows()), static_cast<int>(inputs.cols()), CV_32F);
    for (int i = 0; i < samples.rows; ++i) {
        for (int j = 0; j < samples.cols; ++j)
            samples.at<float>(i, j) = static_cast<float>(inputs(i, j));
    }
    return samples;
}

}  // namespace

Classifier::Classifier() = default;

Classifier Classifier::train(const Eigen::MatrixXd& inputs, const std::vector<SetId>& labels,
                             const ForestOptions& options) {
    if (static_cast<std::size_t>(inputs.rows()) != labels.size() || labels.empty()) {
        throw std::invalid_argument("classifier: one label per training point is needed");
    }
    if (options.trees < 1) throw std::invalid_argument("classifier: at least one tree is needed");
    Classifier classifier;
    classifier.classes_ = labels;
    std::sort(classifier.classes_.begin(), classifier.classes_.end());
    classifier.classes_.erase(std::unique(classifier.classes_.begin(), classifier.classes_.end()),
                              classifier.classes_.end());
    if (classifier.classes_.size() == 1) return classifier;

    cv::Mat responses(static_cast<int>(labels.size()), 1, CV_32S);
    for (std::size_t i = 0; i < labels.size(); ++i) {
        const auto position =
            std::lower_bound(classifier.classes_.begin(), classifier.classes_.end(), labels[i]);
        responses.at<int>(static_cast<int>(i)) =
            static_cast<int>(position - classifier.classes_.begin());
    }
    auto trees = cv::ml::RTrees::create();
    const int depth = options.max_depth > 0 ? options.max_depth
                                            : std::max(2, 2 * static_cast<int>(inputs.cols()));
    trees->setMaxDepth(depth);
    trees->setMinSampleCount(options.min_sample_count);
    trees->setActiveVarCount(static_cast<int>(inputs.cols()));  // all variables at each split
    trees->setCalculateVarImportance(false);
    trees->setTermCriteria(
        cv::TermCriteria(cv::TermCriteria::MAX_ITER, options.trees, 0.0));  // a fixed count
    auto data = cv::ml::TrainData::create(to_float_rows(inputs), cv::ml::ROW_SAMPLE, responses);
    // OpenCV's generator is per thread; seeding it here makes the forest the same on any thread.
    cv::theRNG().state = options.seed == 0 ? 0x9e3779b97f4a7c15ULL : options.seed;
    if (!trees->train(data))
        throw std::runtime_error("classifier: the random forest did not train");
    classifier.forest_ = std::make_shared<const Forest>(Forest{trees});
    return classifier;
}

SetId Classifier::predict(const double* inputs, std::size_t count) const {
    if (classes_.empty()) throw std::logic_error("classifier: not trained");
    if (!forest_) return classes_.front();
    cv::Mat sample(1, static_cast<int>(count), CV_32F);
    for (std::size_t j = 0; j < count; ++j)
        sample.at<float>(0, static_cast<int>(j)) = static_cast<float>(inputs[j]);
    const float label = forest_->trees->predict(sample);
    const long index = std::lround(label);
    if (index < 0 || static_cast<std::size_t>(index) >= classes_.size()) {
        throw std::logic_error("classifier: the forest predicted an unknown class");
    }
    return classes_[static_cast<std::size_t>(index)];
}

std::vector<SetId> Classifier::predict(const Eigen::MatrixXd& inputs) const {
    std::vector<SetId> out(static_cast<std::size_t>(inputs.rows()));
    std::vector<double> row(static_cast<std::size_t>(inputs.cols()));
    for (Eigen::Index i = 0; i < inputs.rows(); ++i) {
        for (Eigen::Index j = 0; j < inputs.cols(); ++j) row[j] = inputs(i, j);
        out[i] = predict(row.data(), row.size());
    }
    return out;
}

int Classifier::trees() const {
    if (!forest_) return 0;
    return static_cast<int>(forest_->trees->getRoots().size());
}

std::string Classifier::serialized_forest() const {
    if (!forest_) return {};
    cv::FileStorage storage(
        ".json", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_JSON);
    forest_->trees->write(storage);
    return storage.releaseAndGetString();
}

Classifier Classifier::restore(std::vector<SetId> classes, const std::string& forest) {
    Classifier classifier;
    classifier.classes_ = std::move(classes);
    if (classifier.classes_.empty()) throw std::invalid_argument("classifier: no classes");
    if (!std::is_sorted(classifier.classes_.begin(), classifier.classes_.end())) {
        throw std::invalid_argument("classifier: classes must be sorted");
    }
    if (classifier.classes_.size() == 1) {
        if (!forest.empty()) throw std::invalid_argument("classifier: a forest for one class");
        return classifier;
    }
    try {
        cv::FileStorage storage(
            forest, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_JSON);
        auto trees = cv::ml::RTrees::create();
        trees->read(storage.root());
        if (!trees->isTrained() || trees->getRoots().empty()) {
            throw std::invalid_argument("classifier: the forest is empty or damaged");
        }
        // Every node must name one of the given classes (labels are class positions).
        const double class_count = static_cast<double>(classifier.classes_.size());
        for (const auto& node : trees->getNodes()) {
            if (!(node.value >= 0.0 && node.value < class_count) ||
                node.value != std::floor(node.value)) {
                throw std::invalid_argument("classifier: the forest predicts a class label (" +
                                            std::to_string(node.value) + ") outside the " +
                                            std::to_string(classifier.classes_.size()) +
                                            " classes of the model");
            }
        }
        classifier.forest_ = std::make_shared<const Forest>(Forest{trees});
    } catch (const cv::Exception& error) {
        throw std::invalid_argument(std::string("classifier: cannot read the forest: ") +
                                    error.what());
    }
    return classifier;
}

}  // namespace cocotte
