#include "print/pdf_finish.hpp"

#include <qpdf/QPDF.hh>
#include <qpdf/QPDFPageDocumentHelper.hh>
#include <qpdf/QPDFWriter.hh>

#include "print/icc.hpp"
#include "print/pdf_cmyk.hpp"
#include "print/provenance.hpp"
#include "print/xmp.hpp"

namespace tessera::print {

namespace {

using Handle = QPDFObjectHandle;

// A date in a document would make every run differ; this one is fixed (as Cairo's is).
constexpr const char* kPdfDate = "D:20000101000000Z";
constexpr const char* kXmpDate = "2000-01-01T00:00:00Z";

Handle box(const PdfBox& b) { return Handle::newArray(QPDFObjectHandle::Rectangle(b.x0, b.y0, b.x1, b.y1)); }

std::string text_of(Handle info, const char* key) {
    Handle v = info.getKey(key);
    return v.isString() ? v.getUTF8Value() : "";
}

// The output intent: the printing condition the file was separated for, its ICC embedded.
Handle output_intent(QPDF& pdf, const PrintSettings& print, const std::string& icc, int components) {
    Handle profile = pdf.newStream(icc);
    profile.getDict().replaceKey("/N", Handle::newInteger(components));
    const std::string condition = print.profile + " (" + (components == 4 ? print.icc.filename().string() : "sRGB") + ")";
    Handle intent = Handle::newDictionary();
    intent.replaceKey("/Type", Handle::newName("/OutputIntent"));
    intent.replaceKey("/S", Handle::newName("/GTS_PDFX"));
    intent.replaceKey("/OutputConditionIdentifier", Handle::newUnicodeString("Custom"));
    intent.replaceKey("/OutputCondition", Handle::newUnicodeString(condition));
    intent.replaceKey("/Info", Handle::newUnicodeString(condition));
    intent.replaceKey("/RegistryName", Handle::newUnicodeString("http://www.color.org"));
    intent.replaceKey("/DestOutputProfile", profile);
    return pdf.makeIndirectObject(intent);
}

}  // namespace

std::string finish_pdf(const std::string& bytes, const PrintSettings& print, const PdfFinish& finish) {
    QPDF pdf;
    const std::string title = (print.provenance.empty() ? "" : print.provenance.section + " ") + finish.role;
    pdf.processMemoryFile(title.c_str(), bytes.data(), bytes.size());
    const bool pdfx = !print.profile.empty();
    Handle catalog = pdf.getRoot();
    if (pdfx) {
        std::string icc = srgb_icc_bytes();
        int components = 3;
        if (print.color == ColorSpace::Cmyk) {
            const CmykTransform cmyk(print);
            separate_pdf_to_cmyk(pdf, cmyk);
            icc = cmyk.icc_bytes();
            components = 4;
        }
        catalog.replaceKey("/OutputIntents", Handle::newArray(std::vector<Handle>{output_intent(pdf, print, icc, components)}));
        for (auto& page : QPDFPageDocumentHelper(pdf).getAllPages()) {
            Handle p = page.getObjectHandle();
            Handle media = p.getKey("/MediaBox");
            p.replaceKey("/TrimBox", finish.trim ? box(*finish.trim) : media.shallowCopy());
            p.replaceKey("/BleedBox", finish.bleed ? box(*finish.bleed) : media.shallowCopy());
        }
    }

    Handle trailer = pdf.getTrailer();
    if (!trailer.getKey("/Info").isDictionary()) trailer.replaceKey("/Info", pdf.makeIndirectObject(Handle::newDictionary()));
    Handle info = trailer.getKey("/Info");
    const Provenance& prov = print.provenance;
    std::string keywords;
    for (const auto& [key, value] : prov.fields()) keywords += (keywords.empty() ? "" : ", ") + key + "=" + value;
    const std::string producer = std::string(kSoftware) + " (libqpdf " + QPDF::QPDFVersion() + ")";
    info.replaceKey("/Title", Handle::newUnicodeString(title));
    info.replaceKey("/Creator", Handle::newUnicodeString(kSoftware));
    info.replaceKey("/Producer", Handle::newUnicodeString(producer));
    info.replaceKey("/CreationDate", Handle::newString(kPdfDate));
    info.replaceKey("/ModDate", Handle::newString(kPdfDate));
    if (!prov.empty()) {
        info.replaceKey("/Subject", Handle::newUnicodeString(prov.text()));
        info.replaceKey("/Keywords", Handle::newUnicodeString(keywords));
    }
    if (pdfx) {
        info.replaceKey("/GTS_PDFXVersion", Handle::newString("PDF/X-4"));
        info.replaceKey("/Trapped", Handle::newName("/False"));
    }

    XmpFields x;
    x.title = title;
    x.description = text_of(info, "/Subject");
    x.keywords = text_of(info, "/Keywords");
    x.creator_tool = kSoftware;
    x.producer = producer;
    x.date = kXmpDate;
    x.document_id = stable_uuid(title + "\n" + prov.text() + "\n" + print.profile);
    x.pdfx4 = pdfx;
    x.provenance = prov;
    Handle metadata = pdf.newStream(xmp_packet(x));
    metadata.getDict().replaceKey("/Type", Handle::newName("/Metadata"));
    metadata.getDict().replaceKey("/Subtype", Handle::newName("/XML"));
    catalog.replaceKey("/Metadata", metadata);

    QPDFWriter w(pdf);
    w.setOutputMemory();
    w.setDeterministicID(true);
    w.setMinimumPDFVersion(pdfx ? "1.6" : "1.5");
    w.write();
    const std::shared_ptr<Buffer> out = w.getBufferSharedPointer();
    return std::string(reinterpret_cast<const char*>(out->getBuffer()), out->getSize());
}

}  // namespace tessera::print
