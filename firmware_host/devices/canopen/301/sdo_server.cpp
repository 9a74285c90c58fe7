// sdo_server.cpp: SDO requests answered from the object dictionary.
#include "devices/canopen/301/sdo_server.hpp"

#include <cstring>

#include "devices/canopen/301/cob_id.hpp"
#include "devices/canopen/301/sdo_abort.hpp"
#include "devices/canopen/301/sdo_protocol.hpp"

namespace amb::host::canopen {

void SdoServer::init(ObjectDictionary &od, int node) {
    od_ = &od;
    node_ = node;
    transfer_ = Transfer::none;
}

void SdoServer::abort(can::CanFrame &r, std::uint16_t index, std::uint8_t sub, std::uint32_t code) {
    r.data.fill(0);
    r.data[0] = sdo::cs_abort << 5;
    put_u16(r.data.data() + 1, index);
    r.data[3] = sub;
    put_u32(r.data.data() + 4, code);
    transfer_ = Transfer::none;
}

bool SdoServer::on_request(const can::CanFrame &q, can::CanFrame &r) {
    if (q.id != cob_sdo_rx + static_cast<std::uint32_t>(node_) || q.extended || q.rtr || q.error) return false;
    r = can::CanFrame{};
    r.id = cob_sdo_tx + static_cast<std::uint32_t>(node_);
    r.len = 8;
    if (q.len != 8) {
        abort(r, index_, sub_, sdo_abort_command);
        return true;
    }
    const std::uint8_t command = q.data[0];
    const std::uint8_t cs = sdo::specifier(command);
    const std::uint16_t index = get_u16(q.data.data() + 1);
    const std::uint8_t sub = q.data[3];
    switch (cs) {
    case sdo::cs_abort:
        transfer_ = Transfer::none;
        return false;  // an abort is not answered
    case sdo::ccs_initiate_upload: {
        std::size_t size = 0;
        const std::uint32_t refused = od_->read(index, sub, buffer_, sizeof buffer_, size);
        if (refused) return abort(r, index, sub, refused), true;
        if (size > sizeof buffer_) return abort(r, index, sub, sdo_abort_out_of_memory), true;
        put_u16(r.data.data() + 1, index);
        r.data[3] = sub;
        if (size <= 4) {
            r.data[0] = static_cast<std::uint8_t>(sdo::scs_initiate_upload << 5 | (4 - size) << 2 | sdo::expedited_bit |
                                                  sdo::size_bit);
            std::memcpy(r.data.data() + 4, buffer_, size);
            transfer_ = Transfer::none;
        } else {
            r.data[0] = sdo::scs_initiate_upload << 5 | sdo::size_bit;
            put_u32(r.data.data() + 4, static_cast<std::uint32_t>(size));
            transfer_ = Transfer::upload, index_ = index, sub_ = sub, size_ = size, offset_ = 0, toggle_ = false;
        }
        return true;
    }
    case sdo::ccs_upload_segment: {
        if (transfer_ != Transfer::upload) return abort(r, index_, sub_, sdo_abort_command), true;
        if (((command & sdo::toggle_bit) != 0) != toggle_) return abort(r, index_, sub_, sdo_abort_toggle), true;
        const std::size_t n = size_ - offset_ < 7 ? size_ - offset_ : 7;
        const bool last = offset_ + n == size_;
        r.data[0] = static_cast<std::uint8_t>(sdo::scs_upload_segment << 5 | (toggle_ ? sdo::toggle_bit : 0) |
                                              (7 - n) << 1 | (last ? sdo::last_segment_bit : 0));
        std::memcpy(r.data.data() + 1, buffer_ + offset_, n);
        offset_ += n;
        toggle_ = !toggle_;
        if (last) transfer_ = Transfer::none;
        return true;
    }
    case sdo::ccs_initiate_download: {
        put_u16(r.data.data() + 1, index);
        r.data[3] = sub;
        if (command & sdo::expedited_bit) {
            const std::size_t n = (command & sdo::size_bit) ? 4u - sdo::expedited_unused(command) : 4u;
            const std::uint32_t refused = od_->write(index, sub, q.data.data() + 4, n);
            if (refused) return abort(r, index, sub, refused), true;
            r.data[0] = sdo::scs_initiate_download << 5;
            transfer_ = Transfer::none;
            if (written_) written_(written_context_, index, sub);
            return true;
        }
        if (!od_->find(index, sub)) return abort(r, index, sub, od_->has_index(index) ? sdo_abort_no_subindex : sdo_abort_no_object), true;
        const std::size_t announced = (command & sdo::size_bit) ? get_u32(q.data.data() + 4) : 0;
        if (announced > sizeof buffer_) return abort(r, index, sub, sdo_abort_length_high), true;
        r.data[0] = sdo::scs_initiate_download << 5;
        transfer_ = Transfer::download, index_ = index, sub_ = sub, size_ = announced, offset_ = 0, toggle_ = false;
        return true;
    }
    case sdo::ccs_download_segment: {
        if (transfer_ != Transfer::download) return abort(r, index_, sub_, sdo_abort_command), true;
        if (((command & sdo::toggle_bit) != 0) != toggle_) return abort(r, index_, sub_, sdo_abort_toggle), true;
        const std::size_t n = 7u - sdo::segment_unused(command);
        if (offset_ + n > sizeof buffer_) return abort(r, index_, sub_, sdo_abort_length_high), true;
        std::memcpy(buffer_ + offset_, q.data.data() + 1, n);
        offset_ += n;
        r.data[0] = static_cast<std::uint8_t>(sdo::scs_download_segment << 5 | (toggle_ ? sdo::toggle_bit : 0));
        toggle_ = !toggle_;
        if (command & sdo::last_segment_bit) {
            if (size_ && offset_ != size_) return abort(r, index_, sub_, sdo_abort_length), true;
            const std::uint32_t refused = od_->write(index_, sub_, buffer_, offset_);
            if (refused) return abort(r, index_, sub_, refused), true;
            transfer_ = Transfer::none;
            if (written_) written_(written_context_, index_, sub_);
        }
        return true;
    }
    default:
        abort(r, index, sub, sdo_abort_command);
        return true;
    }
}

}  // namespace amb::host::canopen
