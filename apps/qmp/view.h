/// @file
/// @brief `qmp view`: the page of qmp/view/view.h for a result file that
/// `qmp plan` wrote.
#pragma once

#include <string>

namespace qmp::cli {

/// `qmp view RESULT.json -o OUT.html`: reads the result, loads the problem
/// file it names (`problem_file`, else `problem`; or `problemPath` if not
/// empty) and writes the page. Returns 0.
/// @throws InputError as view::writeViewHtml, and for a result that cannot
/// be read or whose problem file cannot be found.
int runView(const std::string& resultJson, const std::string& outHtml,
            const std::string& problemPath = "");

}  // namespace qmp::cli
