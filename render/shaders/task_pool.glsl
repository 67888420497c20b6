// VBHH13's task pool (Vinkler, Bittner, Havran, Hapala 2013; docs/algorithms.md section 10), the
// part its applications share (render/gpu_task_pool.h is its host side; gpu_sah.glsl builds
// BVHs with it, gpu_dacrt.glsl traces rays). Task records sit in a buffer with atomic head, tail
// and active_tasks counters; persistent workgroups pop work and push child tasks, and the CPU only
// re-dispatches the workers until the counters say the work is done.
//
// A record is one task in one phase, split into `chunks` work chunks that any workgroups take at
// once (a small task: one chunk). The application keeps its payload in its own buffer at the
// record's index and defines run_task(); the workgroup finishing a phase's last chunk
// (pool_last_chunk) runs the phase's serial step and pushes what follows, so phases of different
// tasks overlap and no workgroup ever waits for another to start. Waits are bounded (a worker that
// finds nothing ends its dispatch) and each workgroup takes at most u_budget work items per
// dispatch, so llvmpipe's per-invocation loop budget is never reached.
//
// Before this part: WG (the workgroup size), POOL_BINDING (three bindings from there on:
// counters, records, trace) and, in the workers' pass, PASS_WORKERS.

layout(local_size_x = WG) in;

const uint POOL_INVALID = 0xffffffffu;

struct PoolRecord {
    uint phase, chunks, chunk_next, chunks_done;
    uint ready;  // set last by the pusher: the record and its payload are written
};

layout(std430, binding = POOL_BINDING) coherent buffer PoolCounters {
    uint head, tail, active_tasks, pool_overflow;
    uint pops, done_flag;
};
layout(std430, binding = POOL_BINDING + 1) coherent buffer PoolRecords { PoolRecord record[]; };
// Per record: the pop sequence number (the pool's clock), the workgroup, the phase (the view).
layout(std430, binding = POOL_BINDING + 2) coherent buffer PoolTrace { uvec4 pool_trace[]; };

uniform uint u_capacity;  // task records
uniform uint u_budget;    // work items per workgroup per dispatch

shared uint s_rec, s_chunk, s_phase, s_stop, s_last;

// A new record's index (active from now on; its payload is the caller's to write before
// pool_publish), or POOL_INVALID when the buffer is full: the overflow flag is set and the host
// redoes the work larger. One invocation calls it.
uint pool_reserve() {
    const uint rec = atomicAdd(tail, 1u);
    if (rec >= u_capacity) {
        atomicExchange(pool_overflow, 1u);
        return POOL_INVALID;
    }
    atomicAdd(active_tasks, 1u);
    return rec;
}

// Makes record `rec` poppable: its phase and chunks, after its payload.
void pool_publish(uint rec, uint phase, uint chunks) {
    record[rec].phase = phase;
    record[rec].chunks = max(chunks, 1u);
    record[rec].chunk_next = 0u;
    record[rec].chunks_done = 0u;
    memoryBarrierBuffer();
    atomicExchange(record[rec].ready, 1u);
}

// The popped task is finished (after its last chunk's serial step pushed what follows it).
void pool_retire() { atomicAdd(active_tasks, 0xffffffffu); }

// Whether this workgroup took the record's last chunk (after its own chunk's work is visible).
// Every invocation calls it.
bool pool_last_chunk(uint rec) {
    memoryBarrierBuffer();
    barrier();
    if (gl_LocalInvocationIndex == 0u)
        s_last = atomicAdd(record[rec].chunks_done, 1u) + 1u == record[rec].chunks ? 1u : 0u;
    barrier();
    memoryBarrierBuffer();
    return s_last != 0u;
}

// Invocation 0 finds work: a chunk of the record at head, or nothing after 256 tries (s_stop: end
// this dispatch; with no task active and none queued the work is done).
void pool_pick() {
    s_stop = 1u;
    for (uint spin = 0u; spin < 256u; ++spin) {
        const uint h = atomicAdd(head, 0u);
        const uint tl = min(atomicAdd(tail, 0u), u_capacity);
        if (h >= tl) {
            if (atomicAdd(active_tasks, 0u) == 0u) {
                atomicExchange(done_flag, 1u);
                return;
            }
            continue;
        }
        if (atomicAdd(record[h].ready, 0u) == 0u) continue;  // a running workgroup writes it
        const uint c = atomicAdd(record[h].chunk_next, 1u);
        if (c >= record[h].chunks) {
            atomicCompSwap(head, h, h + 1u);  // every chunk is taken: the next record
            continue;
        }
        s_rec = h;
        s_chunk = c;
        s_phase = record[h].phase;
        s_stop = 0u;
        if (c == 0u) pool_trace[h] = uvec4(atomicAdd(pops, 1u), gl_WorkGroupID.x, s_phase, 0u);
        return;
    }
}

#ifdef PASS_WORKERS  // the application's workers pass

// The application's step: chunk `chunk` of record `rec` in `phase`, by the whole workgroup.
void run_task(uint rec, uint chunk, uint phase);

// The workers' main(): up to u_budget work items, then the dispatch ends.
void pool_main() {
    for (uint unit = 0u; unit < u_budget; ++unit) {
        if (gl_LocalInvocationIndex == 0u) pool_pick();
        barrier();
        if (s_stop != 0u) return;
        memoryBarrierBuffer();
        const uint rec = s_rec, chunk = s_chunk, phase = s_phase;
        run_task(rec, chunk, phase);
        barrier();
    }
}

#endif
