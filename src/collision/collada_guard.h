// Private to collision/: COLLADA input that Debian's assimp cannot survive.
#pragma once

#include <string>

namespace qmp::collision::detail {

/// Refuses a COLLADA file whose index lists (<p>, <vcount>, <v>) hold a
/// token that is not an integer: assimp 5.2's COLLADA reader never returns
/// on such a list (fuzz/known/collada_index_token_hang.dae). Files with
/// other extensions are not read. @throws qmp::InputError naming the file,
/// the element and its line.
void checkColladaIndexLists(const std::string& path);

}  // namespace qmp::collision::detail
