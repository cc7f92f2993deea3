// Ids: strong integer identifiers for the four kinds of objects in a sculpture document
// (hoops, sectors, stringings, hooks). Each kind has its own type so that a SectorId can never be
// passed where a HoopId is expected. All ids of one document come from one counter, so an id
// value is unique across kinds too; 0 means "no object". Ids are saved in `.sculpt` files.
#pragma once

#include <QHashFunctions>
#include <QMetaType>
#include <QtGlobal>
#include <compare>
#include <functional>

namespace model {

#define STRINGSCULPT_DEFINE_ID(Name)                                                               \
    struct Name {                                                                                  \
        quint64 value = 0;                                                                         \
        constexpr Name() = default;                                                                \
        constexpr explicit Name(quint64 v) : value(v) {}                                           \
        constexpr bool isValid() const { return value != 0; }                                      \
        constexpr explicit operator bool() const { return value != 0; }                            \
        friend constexpr auto operator<=>(const Name&, const Name&) = default;                     \
        friend inline size_t qHash(const Name& id, size_t seed = 0) noexcept {                     \
            return ::qHash(id.value, seed);                                                        \
        }                                                                                          \
    };

STRINGSCULPT_DEFINE_ID(HoopId)
STRINGSCULPT_DEFINE_ID(SectorId)
STRINGSCULPT_DEFINE_ID(StringingId)
STRINGSCULPT_DEFINE_ID(HookId)

#undef STRINGSCULPT_DEFINE_ID

} // namespace model

template <> struct std::hash<model::HoopId> {
    size_t operator()(const model::HoopId& id) const noexcept {
        return std::hash<quint64>{}(id.value);
    }
};
template <> struct std::hash<model::SectorId> {
    size_t operator()(const model::SectorId& id) const noexcept {
        return std::hash<quint64>{}(id.value);
    }
};
template <> struct std::hash<model::StringingId> {
    size_t operator()(const model::StringingId& id) const noexcept {
        return std::hash<quint64>{}(id.value);
    }
};
template <> struct std::hash<model::HookId> {
    size_t operator()(const model::HookId& id) const noexcept {
        return std::hash<quint64>{}(id.value);
    }
};

Q_DECLARE_METATYPE(model::HoopId)
Q_DECLARE_METATYPE(model::SectorId)
Q_DECLARE_METATYPE(model::StringingId)
Q_DECLARE_METATYPE(model::HookId)
