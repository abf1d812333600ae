// Transparent huge pages for the whole process.
#pragma once

namespace ergc::cli {

//! Re-executes the program once with glibc's malloc told to back its memory
//! with transparent huge pages (GLIBC_TUNABLES=glibc.malloc.hugetlb=1), unless
//! the environment already says so or ERGC_NO_HUGE_PAGES is set. Returns
//! normally when it does not re-execute (already set, or exec failed).
//!
//! Why: a 1.2M-triangle mesh touches a few hundred MB of fresh memory, and on
//! this class of virtual machine the 4 KiB page faults cost as much as the
//! ERG itself (measured: `ergc graph` on turbine_loop3, 0.52 s -> 0.24 s of
//! compute). The tunable is read only at start-up, hence the re-exec.
void enable_huge_pages(char** argv);

}  // namespace ergc::cli
