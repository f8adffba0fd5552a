// How a varied value is stored in its `vary.<key>` column of the runs table, so SQL sorts and
// compares numbers as numbers: an integer literal as INTEGER, a finite decimal number as REAL, a
// list or a mapping as its JSON text, anything else (a name, `true`, `.inf`) as its YAML text.
// The rows read back take the plan's YAML text once the stored value is found equal to it.
#pragma once

#include <string>

struct sqlite3_stmt;

namespace cartpole {

struct StoredAxisValue {
  enum class Type { integer, real, text } type = Type::text;
  long long integer = 0;
  double real = 0.0;
  std::string text;

  bool operator==(const StoredAxisValue& other) const;
  // For messages: the value and its SQL type ("0.25 (REAL)").
  std::string description() const;
};

// What a value the plan gives as YAML text is stored as.
StoredAxisValue stored_axis_value(const std::string& yaml_text);

// Binds `value` as parameter `index` of `statement`.
void bind_axis_value(sqlite3_stmt* statement, int index, const StoredAxisValue& value);

// The value of column `column` of the current row; `ok` false for a BLOB or NULL (never stored).
StoredAxisValue read_axis_value(sqlite3_stmt* statement, int column, bool& ok);

}  // namespace cartpole
