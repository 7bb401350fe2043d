// libotslam_prefault.so: a dynamic linker audit module (rtld-audit(7)) named in the otslam
// program's DT_AUDIT entry. Before the dynamic linker relocates a newly mapped library, it makes
// the library's writable segments present and private in one madvise call each
// (MADV_POPULATE_WRITE, Linux 5.14), instead of the page fault per 4 kB page the relocations'
// writes otherwise take. libLLVM (loaded with OSMesa's llvmpipe) alone has 362 000 relocations
// over 8.5 MB of data; on this project's virtual machines a page fault costs about 6 us more than
// populating the page in the batch, and the ~2 700 faults so avoided were 0.02 s of every
// otslam process's start (`otslam --version`: 0.11 s of CPU, 0.09 s with this module). The same
// pages are copied either way; memory use grows only by the few writable pages a library never
// writes. Where the call fails (an older kernel) the pages fault in as before.
//
// Linked as C, without libstdc++: the dynamic linker loads an audit module and its dependencies
// into a namespace of their own, and every dependency is another library to load.
#include <elf.h>
#include <link.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>

#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23  // Linux 5.14; older C libraries' headers lack it
#endif

extern "C" {

__attribute__((visibility("default"))) unsigned int la_version(unsigned int version) {
  return version;  // any version the dynamic linker offers: only la_objopen is used
}

// Called for each object once it is mapped and before it is relocated, its ELF and program
// headers mapped at l_addr (the first segment holds them). The main program and the vDSO have
// l_addr 0 or no writable segment worth it; the module asks for no further callbacks (0).
__attribute__((visibility("default"))) unsigned int la_objopen(struct link_map* map, Lmid_t,
                                                               uintptr_t*) {
  if (map->l_addr == 0) return 0;
  const auto* header = reinterpret_cast<const ElfW(Ehdr)*>(map->l_addr);
  // A library whose first segment does not begin with its ELF header is left to fault as before.
  if (std::memcmp(header->e_ident, ELFMAG, SELFMAG) != 0) return 0;
  const auto* segments = reinterpret_cast<const ElfW(Phdr)*>(map->l_addr + header->e_phoff);
  const auto page = static_cast<uintptr_t>(sysconf(_SC_PAGESIZE));
  for (int i = 0; i < header->e_phnum; ++i) {
    const ElfW(Phdr)& s = segments[i];
    if (s.p_type != PT_LOAD || (s.p_flags & PF_W) == 0) continue;
    const uintptr_t begin = (map->l_addr + s.p_vaddr) & ~(page - 1);
    const uintptr_t end = (map->l_addr + s.p_vaddr + s.p_memsz + page - 1) & ~(page - 1);
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
  }
  return 0;
}

}  // extern "C"
