// An SVG element: the validated bytes of one SVG file and its intrinsic size, and the one
// way it is drawn (librsvg into Cairo). External resources are never loaded: the document
// is parsed without a base file, so librsvg refuses every href but data: URLs (images,
// xi:include, <use> of other files), and nothing outside the file the job names is read.
#pragma once
#include <filesystem>
#include <memory>
#include <string>

typedef struct _cairo cairo_t;
typedef struct _RsvgHandle RsvgHandle;

namespace tessera::print {

struct Element {
    std::filesystem::path source;            // for error messages
    std::shared_ptr<const std::string> svg;  // the file's bytes, shared between copies
    double width = 0, height = 0;            // intrinsic size (SVG user units); only the aspect matters
};

// Reads and validates an SVG file (parses it and renders it once). Throws
// tessera::Error{"cannot read SVG: ...", {path}} on a missing, unreadable, oversized or
// invalid file.
Element load_element(const std::filesystem::path& svg);

// Width and height of the element's box when its longer side is size.
struct BoxSize { double width, height; };
BoxSize element_box(const Element& e, double size);

// A parsed librsvg handle for one element. librsvg handles are not safe to share across
// threads, so each drawing job opens its own.
class ElementRenderer {
public:
    explicit ElementRenderer(const Element& e);  // std::invalid_argument if e was never loaded
    ~ElementRenderer();
    ElementRenderer(const ElementRenderer&) = delete;
    ElementRenderer& operator=(const ElementRenderer&) = delete;
    ElementRenderer(ElementRenderer&& o) noexcept;

    // Draws the whole document fitted into the rectangle (0, 0, box.width, box.height) of
    // the current user space of cr. Throws tessera::Error if librsvg cannot render it.
    void draw(cairo_t* cr, BoxSize box) const;
    RsvgHandle* handle() const { return handle_; }

private:
    std::filesystem::path source_;
    RsvgHandle* handle_;
};

}  // namespace tessera::print
