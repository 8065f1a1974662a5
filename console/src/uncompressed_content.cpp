#include "uncompressed_content.hpp"

#include <memory>
#include <utility>

namespace sistr::console {

void SetUncompressedContent(httplib::Response& res, std::string body,
                            const std::string& content_type) {
    if (body.empty()) {  // nothing to compress, and a provider of length 0 sends no length
        res.set_content(body, content_type);
        return;
    }
    auto shared = std::make_shared<const std::string>(std::move(body));
    res.set_content_provider(
        shared->size(), content_type,
        [shared](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
            return sink.write(shared->data() + offset, length);
        });
}

}  // namespace sistr::console
