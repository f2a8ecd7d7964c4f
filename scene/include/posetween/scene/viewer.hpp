#pragma once
// The HTML viewer: one self-contained page (three.js and the GLB inside,
// no request beyond the page itself) that plays an animated glTF with a
// t slider, the key poses marked on its track. `tween_cli ... -o anim.html`
// writes it around exactly the GLB that `-o anim.glb` writes; this header
// makes the same page around any GLB (Python's posetween.view of a .glb).
// What the page shows and its limits: docs/viewer.md.

#include <string>
#include <string_view>
#include <vector>

namespace posetween::scene {

/// The job's facts the page shows; frame k is at t = k / (frames - 1) and
/// at k / fps seconds in the glTF. frames = 0: taken from the GLB's
/// animation (the frames it holds, at the rate its key times give, the ends
/// as the keys).
struct page_facts {
  std::string title;        ///< shown in the page's corner and its title
  long frames = 0;          ///< N of the job (0: unknown)
  long first = 0, last = 0;  ///< the frame range the GLB holds
  double fps = 24;
  std::vector<long> keys;   ///< the key poses' frames
};

/// The page's bytes before and after the GLB's base64 (so that a writer
/// can stream the GLB between them); `draco`: with three.js's Draco decoder
/// (about 330 KB), for a GLB that uses KHR_draco_mesh_compression.
struct page_around {
  std::string before, after;
};
page_around viewer_page_around(const page_facts& facts, bool draco);

/// Whether a GLB's JSON chunk lists KHR_draco_mesh_compression in
/// extensionsUsed (false for bytes that are not a whole GLB header and JSON).
bool glb_uses_draco(std::string_view glb);

/// The whole page around `glb` (a binary glTF's bytes).
std::string viewer_page(std::string_view glb, const page_facts& facts);

}  // namespace posetween::scene
