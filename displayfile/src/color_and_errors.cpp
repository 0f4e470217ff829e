// The names and GKS numbers of the error codes.
#include <df/error.hpp>

namespace df {

std::string_view error_code_name(ErrorCode code) {
    switch (code) {
    case ErrorCode::SegmentStillOpen:
        return "SegmentStillOpen";
    case ErrorCode::InvalidName:
        return "InvalidName";
    case ErrorCode::NameExists:
        return "NameExists";
    case ErrorCode::NoSegmentOpen:
        return "NoSegmentOpen";
    case ErrorCode::DeleteOpenSegment:
        return "DeleteOpenSegment";
    case ErrorCode::NoSuchSegment:
        return "NoSuchSegment";
    case ErrorCode::InvalidNames:
        return "InvalidNames";
    case ErrorCode::SegmentsStillOpen:
        return "SegmentsStillOpen";
    case ErrorCode::InvalidPriority:
        return "InvalidPriority";
    case ErrorCode::InvalidCoordinate:
        return "InvalidCoordinate";
    case ErrorCode::InvalidArgument:
        return "InvalidArgument";
    case ErrorCode::LimitExceeded:
        return "LimitExceeded";
    }
    return "Unknown";
}

int gks_error_number(ErrorCode code) {
    switch (code) {
    case ErrorCode::SegmentStillOpen:
        return 3;
    case ErrorCode::NoSegmentOpen:
        return 4;
    case ErrorCode::InvalidName:
    case ErrorCode::InvalidNames:
        return 120;
    case ErrorCode::NameExists:
        return 121;
    case ErrorCode::NoSuchSegment:
        return 122;
    case ErrorCode::DeleteOpenSegment:
    case ErrorCode::SegmentsStillOpen:
        return 125;
    case ErrorCode::InvalidPriority:
        return 126;
    case ErrorCode::InvalidCoordinate:
    case ErrorCode::InvalidArgument:
    case ErrorCode::LimitExceeded:
        return 0;
    }
    return 0;
}

} // namespace df
