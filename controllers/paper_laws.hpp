// The paper's four laws as rows of the law table: rendezvous (6), formation (9), formation
// travel (11) and the invariant local law (13), each registered through register_law().
#pragma once

namespace swarmbox {

/// Registers the paper's laws. The law table calls it on its first use; nothing else should.
void register_paper_laws();

}  // namespace swarmbox
