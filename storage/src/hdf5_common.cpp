#include "hdf5_common.h"

namespace swaylab::h5 {

std::recursive_mutex& lock() {
    static std::recursive_mutex m;
    return m;
}

void quiet() {
    static std::once_flag once;
    std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

}  // namespace swaylab::h5
