#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

// The whole run in bounded memory: keeps every stride-th sample; when the capacity is reached
// every other sample is dropped and the stride doubles. A view of a(t) over ten million
// iterations therefore holds at most capacity points.
template <typename T> class DecimatedHistory
{
public:
    explicit DecimatedHistory(std::size_t capacity = 2048) : m_capacity(capacity < 4 ? 4 : capacity)
    {
        m_data.reserve(m_capacity);
    }

    std::size_t capacity() const { return m_capacity; }
    std::size_t size() const { return m_data.size(); }
    bool isEmpty() const { return m_data.empty(); }
    std::int64_t stride() const { return m_stride; }
    const T &at(std::size_t i) const { return m_data[i]; }
    const T &back() const { return m_data.back(); }

    void clear()
    {
        m_data.clear();
        m_stride = 1;
        m_count = 0;
    }

    // Offer one sample per iteration; returns true when it was kept.
    bool offer(const T &value)
    {
        const bool keep = m_count % m_stride == 0;
        ++m_count;
        if (!keep)
            return false;
        if (m_data.size() == m_capacity) {
            std::size_t out = 0;
            for (std::size_t i = 0; i < m_data.size(); i += 2)
                m_data[out++] = m_data[i];
            m_data.resize(out);
            m_stride *= 2;
            if ((m_count - 1) % m_stride != 0)
                return false;
        }
        m_data.push_back(value);
        return true;
    }

private:
    std::size_t m_capacity;
    std::vector<T> m_data;
    std::int64_t m_stride = 1;
    std::int64_t m_count = 0;
};
