#pragma once

#include <cstddef>
#include <vector>

// A fixed-capacity history: push() overwrites the oldest element once full, so memory stays
// flat however long the learner runs. Index 0 is the oldest element kept.
template <typename T> class RingBuffer
{
public:
    explicit RingBuffer(std::size_t capacity = 1) : m_data(capacity > 0 ? capacity : 1) {}

    std::size_t capacity() const { return m_data.size(); }
    std::size_t size() const { return m_size; }
    bool isEmpty() const { return m_size == 0; }

    void clear()
    {
        m_head = 0;
        m_size = 0;
    }

    void push(const T &value)
    {
        m_data[(m_head + m_size) % m_data.size()] = value;
        if (m_size < m_data.size())
            ++m_size;
        else
            m_head = (m_head + 1) % m_data.size();
    }

    const T &at(std::size_t i) const { return m_data[(m_head + i) % m_data.size()]; }
    T &at(std::size_t i) { return m_data[(m_head + i) % m_data.size()]; }
    const T &back() const { return at(m_size - 1); }
    T &back() { return at(m_size - 1); }
    const T &front() const { return at(0); }

private:
    std::vector<T> m_data;
    std::size_t m_head = 0;
    std::size_t m_size = 0;
};
