// The browser window's page as built from lib/web/page/ and lib/model/*.glsl
// (lib/web/embed_page.cmake): the HTML with its script and shaders in place, waiting for a
// map's data.
#pragma once

namespace vitrail::web {

const char* window_page_template();
// The window pass's fragment shader as the page holds it (GLSL ES 3.00), for tests.
const char* window_fragment_shader();
const char* window_physical_fragment_shader();

} // namespace vitrail::web
