#include "print/svg_metadata.hpp"

#include <stdexcept>

#include "print/provenance.hpp"
#include "print/xmp.hpp"

namespace tessera::print {

std::string with_svg_metadata(const std::string& svg, const Provenance& provenance, const std::string& title) {
    if (provenance.empty()) return svg;
    const std::size_t end = svg.rfind("</");  // the root's end tag (also when prefixed: </svg:svg>)
    if (end == std::string::npos) throw std::logic_error("an SVG without a root element");
    XmpFields f;
    f.format = "image/svg+xml";
    f.title = title;
    f.description = provenance.text();
    f.creator_tool = kSoftware;
    f.provenance = provenance;
    return svg.substr(0, end) + "<metadata id=\"tessera-provenance\">\n" + xmp_rdf(f) + "</metadata>\n" + svg.substr(end);
}

}  // namespace tessera::print
