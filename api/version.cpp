#include "ergc/version.h"

namespace ergc {

const char* version() { return ERGC_VERSION_STRING; }

}  // namespace ergc
