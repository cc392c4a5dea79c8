/// @file
/// @brief Reads a qmp problem file (YAML) into a ProblemSpec.
///
/// The format is documented in docs/problem-format.md. The reader is
/// strict so that a typo never silently changes a problem: an unknown key
/// anywhere, a value of the wrong type or a path that does not exist is an
/// error.
#pragma once

#include <string>

#include "qmp/problem/spec.h"

namespace qmp::problem {

/// Reads and checks `path`; relative paths inside it are resolved against
/// the file's folder, and every file it names must exist.
/// @throws InputError with one line "FILE[:LINE:COLUMN]: FIELD: what is wrong".
ProblemSpec loadProblemYaml(const std::string& path);

/// Reads a problem document given as text (YAML, or JSON, which is YAML
/// too) with the same checks. Relative paths in it are resolved against
/// `folder`; `source` stands for the file in messages, in
/// ProblemSpec::sourcePath and, if the document has no name, as its name.
/// @throws InputError with one line "SOURCE[:LINE:COLUMN]: FIELD: what is wrong".
ProblemSpec readProblemYaml(const std::string& text, const std::string& source,
                            const std::string& folder);

}  // namespace qmp::problem
