// sdo_client.cpp: the SDO client's transfers, one frame exchange at a time.
#include "devices/canopen/301/sdo_client.hpp"

#include <cstring>

#include "devices/canopen/301/cob_id.hpp"
#include "devices/canopen/301/sdo_abort.hpp"
#include "devices/canopen/301/sdo_protocol.hpp"

namespace amb::host::canopen {

const char *sdo_result_name(SdoResult result) {
    switch (result) {
    case SdoResult::idle: return "idle";
    case SdoResult::busy: return "busy";
    case SdoResult::done: return "done";
    case SdoResult::aborted: return "aborted";
    case SdoResult::timed_out: return "timed out";
    case SdoResult::overflow: return "response larger than the buffer";
    case SdoResult::send_failed: return "request could not be sent";
    }
    return "?";
}

void SdoClient::init(can::CanBus &bus, const SdoClientConfig &config) {
    bus_ = &bus;
    config_ = config;
    result_ = SdoResult::idle;
}

bool SdoClient::start_upload(std::uint16_t index, std::uint8_t sub, std::uint8_t *buffer, std::size_t capacity,
                             double now_s) {
    return start(true, index, sub, buffer, capacity, nullptr, 0, now_s);
}

bool SdoClient::start_download(std::uint16_t index, std::uint8_t sub, const std::uint8_t *data, std::size_t size,
                               double now_s) {
    return start(false, index, sub, nullptr, 0, data, size, now_s);
}

bool SdoClient::start(bool upload, std::uint16_t index, std::uint8_t sub, std::uint8_t *buffer, std::size_t capacity,
                      const std::uint8_t *data, std::size_t size, double now_s) {
    if (busy()) return false;
    upload_ = upload;
    index_ = index, sub_ = sub;
    buffer_ = buffer, capacity_ = capacity, data_ = data, size_ = size;
    attempt_ = 0;
    begin(now_s);
    return true;
}

void SdoClient::begin(double now_s) {
    ++attempt_;
    result_ = SdoResult::busy;
    abort_code_ = 0;
    phase_ = Phase::initiate;
    transferred_ = 0;
    toggle_ = false;
    request_ = can::CanFrame{};
    request_.id = cob_sdo_rx + static_cast<std::uint32_t>(config_.node);
    request_.len = 8;
    std::uint8_t *d = request_.data.data();
    put_u16(d + 1, index_);
    d[3] = sub_;
    if (upload_) {
        d[0] = sdo::ccs_initiate_upload << 5;
    } else if (size_ <= 4) {
        d[0] = static_cast<std::uint8_t>(sdo::ccs_initiate_download << 5 | (4 - size_) << 2 | sdo::expedited_bit |
                                         sdo::size_bit);
        std::memcpy(d + 4, data_, size_);
    } else {
        d[0] = sdo::ccs_initiate_download << 5 | sdo::size_bit;
        put_u32(d + 4, static_cast<std::uint32_t>(size_));
    }
    send_request(now_s);
}

void SdoClient::send_request(double now_s) {
    deadline_s_ = now_s + config_.timeout_s;
    if (!bus_->try_write(request_)) finish(SdoResult::send_failed);
}

void SdoClient::finish(SdoResult result) { result_ = result; }

void SdoClient::abort_transfer(std::uint32_t code, SdoResult result) {
    can::CanFrame abort{};
    abort.id = cob_sdo_rx + static_cast<std::uint32_t>(config_.node);
    abort.len = 8;
    abort.data[0] = sdo::cs_abort << 5;
    put_u16(abort.data.data() + 1, index_);
    abort.data[3] = sub_;
    put_u32(abort.data.data() + 4, code);
    bus_->try_write(abort);
    abort_code_ = code;
    finish(result);
}

void SdoClient::process(double now_s) {
    if (!busy() || now_s < deadline_s_) return;
    if (attempt_ > config_.retries) return abort_transfer(sdo_abort_timeout, SdoResult::timed_out);
    // Sec. 7.2.4.3.17: a timed-out transfer is aborted before it is tried again from the start.
    abort_transfer(sdo_abort_timeout, SdoResult::busy);
    begin(now_s);
}

bool SdoClient::on_frame(const can::CanFrame &f, double now_s) {
    if (f.id != cob_sdo_tx + static_cast<std::uint32_t>(config_.node) || f.extended || f.rtr || f.error) return false;
    if (!busy()) return true;  // a late answer to a finished transfer
    if (f.len != 8) {
        abort_transfer(sdo_abort_command, SdoResult::aborted);
        return true;
    }
    const std::uint8_t command = f.data[0];
    if (sdo::specifier(command) == sdo::cs_abort) {
        if (get_u16(f.data.data() + 1) == index_ && f.data[3] == sub_) {
            abort_code_ = get_u32(f.data.data() + 4);
            finish(SdoResult::aborted);
        }
        return true;
    }
    if (phase_ == Phase::initiate && (get_u16(f.data.data() + 1) != index_ || f.data[3] != sub_))
        return true;  // a response to another (earlier) request: keep waiting
    if (upload_) on_upload_response(f);
    else on_download_response(f);
    if (busy()) send_request(now_s);
    return true;
}

void SdoClient::on_upload_response(const can::CanFrame &f) {
    const std::uint8_t command = f.data[0];
    std::uint8_t *req = request_.data.data();
    if (phase_ == Phase::initiate) {
        if (sdo::specifier(command) != sdo::scs_initiate_upload) return abort_transfer(sdo_abort_command, SdoResult::aborted);
        if (command & sdo::expedited_bit) {
            const std::size_t n = (command & sdo::size_bit) ? 4u - sdo::expedited_unused(command) : 4u;
            if (n > capacity_) return abort_transfer(sdo_abort_out_of_memory, SdoResult::overflow);
            std::memcpy(buffer_, f.data.data() + 4, n);
            transferred_ = n;
            return finish(SdoResult::done);
        }
        const std::size_t announced = (command & sdo::size_bit) ? get_u32(f.data.data() + 4) : 0;
        if (announced > capacity_) return abort_transfer(sdo_abort_out_of_memory, SdoResult::overflow);
        phase_ = Phase::segments;
    } else {
        if (sdo::specifier(command) != sdo::scs_upload_segment) return abort_transfer(sdo_abort_command, SdoResult::aborted);
        if (((command & sdo::toggle_bit) != 0) != toggle_) return abort_transfer(sdo_abort_toggle, SdoResult::aborted);
        const std::size_t n = 7u - sdo::segment_unused(command);
        if (transferred_ + n > capacity_) return abort_transfer(sdo_abort_out_of_memory, SdoResult::overflow);
        std::memcpy(buffer_ + transferred_, f.data.data() + 1, n);
        transferred_ += n;
        if (command & sdo::last_segment_bit) return finish(SdoResult::done);
        toggle_ = !toggle_;
    }
    // Ask for the next segment.
    std::memset(req, 0, 8);
    req[0] = static_cast<std::uint8_t>(sdo::ccs_upload_segment << 5 | (toggle_ ? sdo::toggle_bit : 0));
}

void SdoClient::on_download_response(const can::CanFrame &f) {
    const std::uint8_t command = f.data[0];
    std::uint8_t *req = request_.data.data();
    if (phase_ == Phase::initiate) {
        if (sdo::specifier(command) != sdo::scs_initiate_download)
            return abort_transfer(sdo_abort_command, SdoResult::aborted);
        if (size_ <= 4) return finish(SdoResult::done);
        phase_ = Phase::segments;
    } else {
        if (sdo::specifier(command) != sdo::scs_download_segment)
            return abort_transfer(sdo_abort_command, SdoResult::aborted);
        if (((command & sdo::toggle_bit) != 0) != toggle_) return abort_transfer(sdo_abort_toggle, SdoResult::aborted);
        toggle_ = !toggle_;
        if (transferred_ == size_) return finish(SdoResult::done);
    }
    // Send the next segment of up to 7 bytes.
    const std::size_t n = size_ - transferred_ < 7 ? size_ - transferred_ : 7;
    std::memset(req, 0, 8);
    const bool last = transferred_ + n == size_;
    req[0] = static_cast<std::uint8_t>(sdo::ccs_download_segment << 5 | (toggle_ ? sdo::toggle_bit : 0) |
                                       (7 - n) << 1 | (last ? sdo::last_segment_bit : 0));
    std::memcpy(req + 1, data_ + transferred_, n);
    transferred_ += n;
}

}  // namespace amb::host::canopen
