// The keys of the matrix-product method (docs/derivation-format.md):
// elementary [matrices], [[products]] of them, the product that is the
// rotation matrix, and [[steps]] that each compute one entry of a product.

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "derivation/messages.hpp"
#include "derivation/method_reader.hpp"

namespace dc::derivation::detail {
namespace {

class MatrixProductReader : SchemaReader {
 public:
  explicit MatrixProductReader(LoadContext& context)
      : SchemaReader(context.schema),
        problems_(context.schema.problems()),
        derivation_(context.derivation) {}

  void read(const TableReader& top) {
    auto rotation_matrix = read_name(top.required("rotation-matrix"), "'rotation-matrix'");
    read_matrices(top.required("matrices"));
    read_products(top.required("products"));
    if (rotation_matrix) {
      check_known_product(*rotation_matrix);
      derivation_.rotation_matrix = std::move(*rotation_matrix);
    }
    read_product_steps(top.required("steps"));
  }

 private:
  void read_matrices(const toml::node* node) {
    const toml::table* matrices = read_table(node, "'matrices'");
    if (matrices == nullptr) return;
    if (matrices->empty()) report(*matrices, "[matrices] defines no matrix");
    for (const auto& [key, value] : entries_in_file_order(*matrices)) {
      ElementaryMatrix matrix;
      matrix.name = {std::string(key->str()), position_of(*key)};
      matrix_names_.insert(matrix.name.text);
      const std::string subject = "matrix " + shown(matrix.name.text);
      if (!is_label(matrix.name.text)) {
        problems_.add(matrix.name.position, subject + " must be named without spaces");
      }
      const toml::table* table = read_table(value, subject);
      if (table == nullptr) continue;
      matrix.position = position_of(*table);
      TableReader reader(problems_, *table, matrix.position,
                         "in [matrices." + printable(matrix.name.text) + "]", subject,
                         {"axis", "angle", "entries"});
      if (auto axis = read_axis(reader.required("axis"))) matrix.axis = *axis;
      if (auto angle = read_expression(reader.required("angle"), "'angle'")) {
        matrix.angle = std::move(*angle);
      }
      if (auto entries = read_entries(reader.required("entries"))) {
        matrix.entries = std::move(*entries);
      }
      reader.report_unknown_keys();
      derivation_.matrices.push_back(std::move(matrix));
    }
  }

  std::optional<MatrixText> read_entries(const toml::node* node) {
    const toml::array* rows = read_array(node, "'entries'");
    if (rows == nullptr) return std::nullopt;
    bool complete = rows->size() == 3;
    if (!complete) {
      report(*rows, "'entries' must have 3 rows, not " + std::to_string(rows->size()));
    }
    MatrixText entries;
    for (std::size_t r = 0; r < std::min<std::size_t>(rows->size(), 3); ++r) {
      const std::string row_name = "row " + std::to_string(r + 1) + " of 'entries'";
      const toml::array* row = read_array(rows->get(r), row_name);
      if (row == nullptr) {
        complete = false;
        continue;
      }
      if (row->size() != 3) {
        report(*row, row_name + " must have 3 entries, not " + std::to_string(row->size()));
        complete = false;
      }
      for (std::size_t c = 0; c < std::min<std::size_t>(row->size(), 3); ++c) {
        auto entry = read_expression(row->get(c), "entry (" + std::to_string(r + 1) + ", " +
                                                      std::to_string(c + 1) + ") of 'entries'");
        if (entry) {
          entries[r][c] = std::move(*entry);
        } else {
          complete = false;
        }
      }
    }
    if (!complete) return std::nullopt;
    return entries;
  }

  void read_products(const toml::node* node) {
    const std::vector<const toml::table*> tables = read_table_array(node, "products");
    for (const toml::table* table : tables) {
      const toml::node* name = table->get("name");
      if (name != nullptr && name->is_string()) all_products_.insert(name->as_string()->get());
    }
    products_known_ = node != nullptr && node->is_array();
    UniqueNames names("product name");
    for (const toml::table* table : tables) {
      Product product;
      product.position = position_of(*table);
      TableReader reader(problems_, *table, product.position, "in [[products]]", "this product",
                         {"name", "factors"});
      if (auto name = read_name(reader.required("name"), "'name'")) {
        reader.set_subject("product " + shown(name->text));
        names.add(*name, problems_);
        if (matrix_names_.contains(name->text)) {
          problems_.add(name->position,
                        "product " + shown(name->text) + " has the name of a matrix");
        } else if (!is_label(name->text)) {
          problems_.add(name->position, reader.subject() + " must be named without spaces");
        }
        product.name = std::move(*name);
      }
      if (auto factors = read_names(reader.required("factors"), "'factors'")) {
        if (factors->empty()) {
          report(*reader.optional("factors"), "'factors' must name at least one matrix or product");
        }
        for (const Name& factor : *factors) check_factor(factor);
        product.factors = std::move(*factors);
      }
      reader.report_unknown_keys();
      if (!product.name.text.empty() && defined_product_set_.insert(product.name.text).second) {
        defined_products_.push_back(product.name.text);
      }
      derivation_.products.push_back(std::move(product));
    }
  }

  // A factor is an elementary matrix or a product defined above.
  void check_factor(const Name& factor) {
    if (matrix_names_.contains(factor.text) || defined_product_set_.contains(factor.text)) return;
    if (all_products_.contains(factor.text)) {
      problems_.add(factor.position, "product " + shown(factor.text) +
                                         " is used before it is defined (a product's factors "
                                         "are matrices or products above it)");
      return;
    }
    problems_.add(
        factor.position,
        "unknown factor " + shown(factor.text) + " (matrices: " + joined(matrix_names_) +
            (defined_products_.empty() ? "" : "; products so far: " + joined(defined_products_)) +
            ")");
  }

  void check_known_product(const Name& name) {
    if (!products_known_ || all_products_.contains(name.text)) return;
    problems_.add(name.position, "unknown product " + shown(name.text) +
                                     " (products: " + joined(all_products_) + ")");
  }

  void read_product_steps(const toml::node* node) {
    UniqueNames ids("step id");
    for (const toml::table* table : read_table_array(node, "steps")) {
      ProductStep step;
      step.position = position_of(*table);
      TableReader reader(problems_, *table, step.position, "in [[steps]]", "this step",
                         {"id", "equation", "product", "target", "instance", "result"});
      read_step_id(reader, step.id, ids, "step");
      if (auto equation = read_string(reader.required("equation"), "'equation'")) {
        step.equation = *equation;
      }
      if (auto product = read_name(reader.required("product"), "'product'")) {
        check_known_product(*product);
        step.product = std::move(*product);
      }
      if (auto target = read_name(reader.required("target"), "'target'")) {
        check_product_entry(*target);
        step.target = std::move(*target);
      }
      if (auto instance = read_expression(reader.required("instance"), "'instance'")) {
        step.instance = std::move(*instance);
      }
      if (auto result = read_expression(reader.required("result"), "'result'")) {
        step.result = std::move(*result);
      }
      reader.report_unknown_keys();
      derivation_.product_steps.push_back(std::move(step));
    }
  }

  void check_product_entry(const Name& target) {
    const std::string& t = target.text;
    const auto index = [](char c) { return c >= '1' && c <= '3'; };
    if (t.size() == 3 && t[0] >= 'a' && t[0] <= 'z' && index(t[1]) && index(t[2])) return;
    problems_.add(target.position,
                  "'target' must be a lowercase letter and a row and a column from 1 to 3, as "
                  "p12, not " +
                      shown(t));
  }

  Problems& problems_;
  Derivation& derivation_;
  std::set<std::string, std::less<>> matrix_names_;
  std::set<std::string, std::less<>> all_products_;
  std::vector<std::string> defined_products_;
  std::set<std::string, std::less<>> defined_product_set_;
  bool products_known_ = false;
};

void read_matrix_product(LoadContext& context, const TableReader& top) {
  read_derives(context, top.optional("derives"));
  MatrixProductReader(context).read(top);
}

constexpr std::array<std::string_view, 5> matrix_product_keys{"rotation-matrix", "matrices",
                                                              "products", "derives", "steps"};

}  // namespace

const MethodReader matrix_product_reader{Method::matrix_product, matrix_product_keys, nullptr,
                                         read_matrix_product};

}  // namespace dc::derivation::detail
