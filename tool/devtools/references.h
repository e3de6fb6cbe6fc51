// The reference images a field self-test compares a host's pixels with: each scene's raw baked
// master (GLSL 4.50, before any compilation) drawn on OSMesa (llvmpipe) at every view of the
// scene, small (kReferenceWidth x kReferenceHeight), written beside the variants as
// references/SCENE-VIEW.png and listed in the manifest's "references" (`build --references`).
#pragma once

#include <filesystem>
#include <vector>

#include "build/variant.h"
#include "core/diagnostics.h"

namespace sb {

inline constexpr int kReferenceWidth = 64;
inline constexpr int kReferenceHeight = 48;

// Renders the references of every scene the requests name into dir/references/ and adds their
// list to `manifest` (written by build_variants just before), by temporary file and rename.
// Nothing is changed when a render fails.
bool add_reference_images(const std::vector<VariantRequest>& requests,
                          const std::filesystem::path& dir, const std::filesystem::path& manifest,
                          Diagnostics& diags);

}  // namespace sb
